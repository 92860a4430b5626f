// Drives the real main window as a user would: QTest presses and key clicks, moves
// with the button held, wheel turns, drops; and answers modal dialogs from a timer.
#pragma once

#include <functional>
#include <memory>

#include <QApplication>
#include <QDir>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QLineEdit>
#include <QMessageBox>
#include <QMimeData>
#include <QPointer>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QWheelEvent>

#include "ctab/image_io.h"

#include "english_plurals.h"
#include "main_window.h"
#include "preview/segmentation_preview.h"
#include "views/image_canvas.h"
#include "views/image_view_area.h"
#include "views/view_transform.h"

namespace studio::test {

inline QString sourcePath(const QString& relative) {
  return QDir(QStringLiteral(CTAB_SOURCE_DIR)).filePath(relative);
}

/// Settings and data of the tests stay out of the user's, and out of each other's:
/// ctest runs the same program on two platforms at once, so each process gets its
/// own folder for settings and application data.
inline void isolateSettings() {
  static QTemporaryDir home;
  for (const char* kind : {"XDG_CONFIG_HOME", "XDG_DATA_HOME", "XDG_CACHE_HOME"})
    qputenv(kind, QDir(home.path()).filePath(QString::fromLatin1(kind)).toLocal8Bit());
  QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope,
                     QDir(home.path()).filePath("settings"));
  QApplication::setOrganizationName("ColortableStudioTests");
  QApplication::setApplicationName("ctab-studio-tests");
}

/// A main window at the size the tests assume, shown and asked to activate (what a
/// window manager does; Xvfb has none). Wait with QTest::qWaitForWindowActive.
inline std::unique_ptr<MainWindow> showMainWindow() {
  installEnglishPlurals();  // as ctab-studio's main does
  auto window = std::make_unique<MainWindow>();
  window->resize(1280, 800);
  window->show();
  window->activateWindow();
  return window;
}

/// A window as a first start sees it: the tests' own settings, cleared (no frames,
/// docks or recent files of another test), shown and asked to activate.
inline std::unique_ptr<MainWindow> freshMainWindow() {
  isolateSettings();
  QSettings().clear();
  return showMainWindow();
}

/// The view position of the centre of image pixel (x, y).
inline QPoint viewPoint(const ImageCanvas* canvas, double x, double y) {
  return canvas->transform()->toView(QPointF(x + 0.5, y + 0.5)).toPoint();
}

/// A move with buttons held (QTest::mouseMove sends none in Qt 5).
inline void moveWithButton(QWidget* widget, QPoint pos, Qt::MouseButtons buttons = Qt::LeftButton,
                           Qt::KeyboardModifiers modifiers = Qt::NoModifier) {
  QMouseEvent event(QEvent::MouseMove, pos, widget->mapToGlobal(pos), Qt::NoButton, buttons,
                    modifiers);
  QApplication::sendEvent(widget, &event);
}

/// Press at the first point, move through the others, release at the last.
inline void drag(QWidget* widget, const std::vector<QPoint>& path,
                 Qt::KeyboardModifiers modifiers = Qt::NoModifier) {
  QTest::mousePress(widget, Qt::LeftButton, modifiers, path.front());
  for (std::size_t i = 1; i < path.size(); ++i)
    moveWithButton(widget, path[i], Qt::LeftButton, modifiers);
  QTest::mouseRelease(widget, Qt::LeftButton, modifiers, path.back());
}

inline void wheel(QWidget* widget, QPoint pos, int delta) {
  QWheelEvent event(QPointF(pos), QPointF(widget->mapToGlobal(pos)), QPoint(), QPoint(0, delta),
                    Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
  QApplication::sendEvent(widget, &event);
}

inline void dropFiles(QWidget* target, const QStringList& paths) {
  auto* mime = new QMimeData;
  QList<QUrl> urls;
  for (const QString& p : paths)
    urls << QUrl::fromLocalFile(p);
  mime->setUrls(urls);
  const QPoint at = target->rect().center();
  QDragEnterEvent enter(at, Qt::CopyAction, mime, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(target, &enter);
  QDropEvent drop(at, Qt::CopyAction, mime, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(target, &drop);
  delete mime;
}

/// Runs `answer` on the next modal dialog as soon as it appears. The watcher can be
/// deleted to stop waiting (it deletes itself once it has answered). `after`: a dialog
/// still closing (a file dialog that asks more once accepted), never answered.
inline QPointer<QTimer> answerNextDialog(std::function<void(QWidget*)> answer,
                                         const QWidget* after = nullptr) {
  auto* timer = new QTimer;
  timer->setInterval(10);
  QObject::connect(timer, &QTimer::timeout, [timer, answer, after] {
    if (QWidget* modal = QApplication::activeModalWidget(); modal && modal != after) {
      timer->stop();
      timer->deleteLater();
      answer(modal);
    }
  });
  timer->start();
  return timer;
}

/// Chooses `path` in a file dialog and accepts it, as a user typing the name and
/// pressing Enter. (QFileDialog::selectFile() leaves the name alone while its line
/// edit has focus, which it gets at some point after the dialog shows: a test that
/// used it answered an empty name now and then.) A dialog still open afterwards is
/// closed as accepted, so that no test can hang on it.
inline void acceptFileDialog(QFileDialog* dialog, const QString& path) {
  const QFileInfo info(path);
  dialog->setDirectory(info.absolutePath());
  if (auto* name = dialog->findChild<QLineEdit*>("fileNameEdit"))
    name->setText(info.fileName());
  else
    dialog->selectFile(path);
  static_cast<QDialog*>(dialog)->accept();
  if (dialog->isVisible()) static_cast<QDialog*>(dialog)->done(QDialog::Accepted);
}

/// Where the platform delivers a key press: the focus widget, else the window.
inline void pressKey(QWidget* window, Qt::Key key,
                     Qt::KeyboardModifiers modifiers = Qt::NoModifier) {
  QWidget* target = QApplication::focusWidget() ? QApplication::focusWidget() : window;
  QTest::keyClick(target, key, modifiers);
}

inline void writeBytes(const QString& path, const QByteArray& bytes) {
  QFile f(path);
  QVERIFY(f.open(QIODevice::WriteOnly));
  QCOMPARE(f.write(bytes), qint64(bytes.size()));
}

/// Chooses `path` in the next file dialog, then answers the dialog that follows it.
inline void answerFileDialogThen(const QString& path, std::function<void(QWidget*)> next) {
  answerNextDialog([path, next](QWidget* modal) {
    auto* dialog = qobject_cast<QFileDialog*>(modal);
    QVERIFY(dialog);
    answerNextDialog(next, dialog);
    acceptFileDialog(dialog, path);
  });
}

/// Answers a file dialog with a path, as a user typing it and pressing Enter; then
/// the message box that may follow (an export's report of what it could not keep).
inline void answerFileDialog(const QString& path, QString* report = nullptr) {
  answerNextDialog([path, report](QWidget* modal) {
    auto* dialog = qobject_cast<QFileDialog*>(modal);
    QVERIFY(dialog);
    if (report)
      answerNextDialog(
          [report](QWidget* box) {
            *report =
                qobject_cast<QMessageBox*>(box) ? qobject_cast<QMessageBox*>(box)->text() : "?";
            box->close();
          },
          dialog);
    acceptFileDialog(dialog, path);  // QFileDialog::accept, as Enter does
  });
}

/// Lets the preview catch up with every edit.
inline void settle(MainWindow& window) {
  QApplication::processEvents();
  window.preview()->flush();
  QApplication::processEvents();
}

}  // namespace studio::test
