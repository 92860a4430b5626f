#include "flows/thread_wake.h"

#include <sys/eventfd.h>
#include <unistd.h>

#include <cstdint>

#include <QSocketNotifier>

namespace studio {

ThreadWake::ThreadWake(QObject* parent) : QObject(parent), fd_(::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC)) {
  if (fd_ < 0) qFatal("eventfd: cannot create the live source's wake-up");
  notifier_ = new QSocketNotifier(fd_, QSocketNotifier::Read, this);
  connect(notifier_, &QSocketNotifier::activated, this, [this] {
    std::uint64_t count = 0;
    while (::read(fd_, &count, sizeof count) == sizeof count) {
    }  // drained: every wake so far is this one
    emit woken();
  });
}

ThreadWake::~ThreadWake() {
  delete notifier_;
  ::close(fd_);
}

void ThreadWake::wake() const {
  const std::uint64_t one = 1;
  [[maybe_unused]] const ssize_t written = ::write(fd_, &one, sizeof one);
}

}  // namespace studio
