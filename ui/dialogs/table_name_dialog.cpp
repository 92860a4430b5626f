#include "dialogs/table_name_dialog.h"

#include <QDialogButtonBox>
#include <QLabel>
#include <QLineEdit>
#include <QVBoxLayout>

namespace studio {

TableNameDialog::TableNameDialog(const QString& title, const QString& prompt,
                                 const QString& proposal, Refusal refusal, QWidget* parent)
    : QDialog(parent), refusal_(std::move(refusal)), edit_(new QLineEdit(proposal, this)),
      error_(new QLabel(this)) {
  setObjectName("tableNameDialog");
  setWindowTitle(title);
  edit_->setObjectName("tableName");
  edit_->selectAll();
  error_->setObjectName("tableNameError");
  error_->setWordWrap(true);
  error_->setStyleSheet("QLabel { color: #c0392b; }");
  error_->hide();
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  connect(buttons, &QDialogButtonBox::accepted, this, &TableNameDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  connect(edit_, &QLineEdit::textEdited, error_, &QWidget::hide);
  auto* layout = new QVBoxLayout(this);
  auto* label = new QLabel(prompt, this);
  label->setWordWrap(true);
  layout->addWidget(label);
  layout->addWidget(edit_);
  layout->addWidget(error_);
  layout->addWidget(buttons);
  resize(420, sizeHint().height());
}

QString TableNameDialog::name() const {
  return edit_->text().trimmed();
}

void TableNameDialog::accept() {
  const QString why = refusal_ ? refusal_(name()) : QString();
  if (!why.isEmpty()) {
    error_->setText(why);
    error_->show();
    edit_->setFocus();
    edit_->selectAll();
    return;  // open: the user mends the name or cancels
  }
  QDialog::accept();
}

}  // namespace studio
