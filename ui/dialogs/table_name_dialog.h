// Asks for a table's name (add, duplicate, rename). A name the document refuses is
// explained under the field and the dialog stays open with the name to mend, instead
// of closing on Enter and reporting the error afterwards.
#pragma once

#include <functional>

#include <QDialog>

class QLabel;
class QLineEdit;

namespace studio {

class TableNameDialog : public QDialog {
  Q_OBJECT
 public:
  /// Why a name cannot be taken ("" when it can).
  using Refusal = std::function<QString(const QString&)>;

  TableNameDialog(const QString& title, const QString& prompt, const QString& proposal,
                  Refusal refusal, QWidget* parent = nullptr);

  /// The name typed, without surrounding spaces.
  QString name() const;
  void accept() override;

 private:
  Refusal refusal_;
  QLineEdit* edit_;
  QLabel* error_;
};

}  // namespace studio
