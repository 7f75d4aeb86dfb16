#pragma once
// Shared by the full-disk GUI tests: a file-size limit on this process (RLIMIT_FSIZE, SIGXFSZ
// ignored, so write(2) fails with EFBIG as it fails with ENOSPC on a full disk) and a script that
// answers modal dialogs (file dialogs, message boxes) from a timer, since exec() blocks the test.
#include <sys/resource.h>

#include <QAbstractButton>
#include <QApplication>
#include <QFileDialog>
#include <QLineEdit>
#include <QMessageBox>
#include <QTimer>
#include <functional>
#include <utility>
#include <vector>

namespace magcal::test {

/// Limits the size of every file this process writes while it lives (or until lift()).
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    getrlimit(RLIMIT_FSIZE, &saved_);
    rlimit limited = saved_;
    limited.rlim_cur = bytes;
    ok_ = setrlimit(RLIMIT_FSIZE, &limited) == 0;
  }
  ~FileSizeLimit() { lift(); }
  FileSizeLimit(const FileSizeLimit&) = delete;
  FileSizeLimit& operator=(const FileSizeLimit&) = delete;
  void lift() { setrlimit(RLIMIT_FSIZE, &saved_); }
  [[nodiscard]] bool ok() const { return ok_; }

 private:
  rlimit saved_{};
  bool ok_ = false;
};

inline QMessageBox* visibleBox(const QString& title) {
  for (QWidget* w : QApplication::topLevelWidgets())
    if (auto* box = qobject_cast<QMessageBox*>(w);
        box && box->isVisible() && box->windowTitle() == title)
      return box;
  return nullptr;
}

inline QAbstractButton* buttonWithText(QMessageBox* box, const QString& text) {
  for (QAbstractButton* b : box->buttons())
    if (b->text() == text) return b;
  return nullptr;
}

/// Answers the next modal dialogs in order, each step once, polled every 50 ms.
class ModalScript : public QObject {
 public:
  using Step = std::function<bool(QWidget*)>;  // true once the step has handled the dialog
  explicit ModalScript(std::vector<Step> steps) : steps_(std::move(steps)) {
    connect(&timer_, &QTimer::timeout, this, [this] {
      QWidget* modal = QApplication::activeModalWidget();
      if (!modal || next_ >= steps_.size() || modal == last_) return;
      if (steps_[next_](modal)) {
        last_ = modal;
        ++next_;
      }
    });
    timer_.start(50);
  }
  [[nodiscard]] std::size_t done() const { return next_; }

 private:
  std::vector<Step> steps_;
  std::size_t next_ = 0;
  QWidget* last_ = nullptr;
  QTimer timer_;
};

/// Types `path` into Qt's own file dialog (a file or, in a folder dialog, a folder) and accepts.
inline ModalScript::Step chooseFile(const QString& path) {
  return [path](QWidget* w) {
    auto* dialog = qobject_cast<QFileDialog*>(w);
    if (!dialog) return false;
    // Typed as a user would: selectFile() is undone when the dialog's folder finishes loading.
    auto* name = dialog->findChild<QLineEdit*>(QStringLiteral("fileNameEdit"));
    if (!name) return false;
    name->setText(path);
    QMetaObject::invokeMethod(dialog, "accept", Qt::QueuedConnection);
    return true;
  };
}

/// Keeps the message box's text in *text and clicks the button labelled `button`.
inline ModalScript::Step clickInBox(const QString& button, QString* text) {
  return [button, text](QWidget* w) {
    auto* box = qobject_cast<QMessageBox*>(w);
    if (!box) return false;
    *text = box->text();
    QAbstractButton* b = buttonWithText(box, button);
    if (!b) return false;
    b->click();
    return true;
  };
}

}  // namespace magcal::test
