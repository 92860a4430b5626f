#include "dialogs/open_source_dialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSettings>
#include <QVBoxLayout>

#include "ctab/live/source_spec.h"

namespace studio {

QStringList OpenSourceDialog::cameraDevices() {
  QStringList devices;
  for (const QString& name : QDir("/dev").entryList({"video*"}, QDir::System, QDir::Name))
    devices << "/dev/" + name;
  return devices;
}

OpenSourceDialog::OpenSourceDialog(const QString& current, bool loop, QWidget* parent)
    : QDialog(parent), source_(new QComboBox(this)), loop_(new QCheckBox(tr("&Loop a video file"), this)),
      kind_(new QLabel(this)) {
  setObjectName("openSourceDialog");
  setWindowTitle(tr("Open Source"));
  source_->setObjectName("sourceEdit");
  source_->setEditable(true);
  source_->setInsertPolicy(QComboBox::NoInsert);
  source_->setMinimumWidth(source_->fontMetrics().horizontalAdvance(QString(52, 'x')));
  // The recent sources first, then the cameras present that are not among them.
  QStringList items = QSettings().value("live/recentSources").toStringList();
  for (const QString& device : cameraDevices())
    if (!items.contains(device)) items << device;
  source_->addItems(items);
  source_->setCurrentText(current.isEmpty() && !items.isEmpty() ? items.first() : current);
  source_->lineEdit()->setPlaceholderText(tr("http://robot:8080/stream.mjpg, /dev/video0, run.avi, logs/"));
  source_->setToolTip(tr("A URL (HTTP MJPEG, RTSP), a camera device, a video file (AVI, MP4, MKV) "
                         "or a folder to watch as frames arrive in it"));
  loop_->setChecked(loop);
  kind_->setObjectName("sourceKind");
  kind_->setWordWrap(true);

  auto* browseFile = new QPushButton(tr("Video &File..."), this);
  auto* browseFolder = new QPushButton(tr("F&older..."), this);
  connect(browseFile, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Video file"), QString(), tr("Videos (*.avi *.mp4 *.mkv *.mov *.mjpg *.webm);;All files (*)"));
    if (!path.isEmpty()) source_->setCurrentText(path);
  });
  connect(browseFolder, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getExistingDirectory(this, tr("Folder to watch"));
    if (!path.isEmpty()) source_->setCurrentText(path);
  });
  connect(source_, &QComboBox::currentTextChanged, this, &OpenSourceDialog::describe);

  auto* row = new QHBoxLayout;
  row->addWidget(source_, 1);
  row->addWidget(browseFile);
  row->addWidget(browseFolder);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Open | QDialogButtonBox::Cancel, this);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(new QLabel(tr("&Source:"), this));
  static_cast<QLabel*>(layout->itemAt(0)->widget())->setBuddy(source_);
  layout->addLayout(row);
  layout->addWidget(kind_);
  layout->addWidget(loop_);
  layout->addWidget(buttons);
  describe();
}

void OpenSourceDialog::describe() {
  const QString text = source().trimmed();
  if (text.isEmpty()) {
    kind_->setText(tr("Type or choose what to play."));
    return;
  }
  const ctab::SourceSpec spec = ctab::classifySource(text.toStdString());
  static const char* const notes[] = {
      QT_TR_NOOP("A video file, played at its own frame rate."),
      QT_TR_NOOP("A network stream: frames as the robot or camera serves them."),
      QT_TR_NOOP("A camera, at the resolution and frame rate it offers."),
      QT_TR_NOOP("A watched folder: its frames, and each new one once it is complete."),
  };
  kind_->setText(tr(notes[static_cast<int>(spec.kind)]));
  loop_->setEnabled(spec.kind == ctab::SourceKind::File);
}

QString OpenSourceDialog::source() const {
  return source_->currentText().trimmed();
}

bool OpenSourceDialog::loop() const {
  return loop_->isChecked();
}

}  // namespace studio
