#include "dialogs/metadata_dialog.h"

#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLineEdit>
#include <QPlainTextEdit>

namespace studio {

MetadataDialog::MetadataDialog(const ctab::Metadata& metadata, QWidget* parent)
    : QDialog(parent), original_(metadata), notes_(new QPlainTextEdit(this)) {
  setWindowTitle(tr("Table metadata"));
  auto* form = new QFormLayout(this);
  const std::pair<const char*, QString> keys[] = {{"venue", tr("Venue")},
                                                  {"lighting", tr("Lighting")},
                                                  {"camera", tr("Camera")},
                                                  {"author", tr("Author")}};
  for (const auto& [key, label] : keys) {
    auto* edit = new QLineEdit(this);
    edit->setObjectName(QString("metadata_%1").arg(key));
    const auto it = metadata.find(key);
    if (it != metadata.end()) edit->setText(QString::fromStdString(it->second));
    form->addRow(label, edit);
    fields_[key] = edit;
  }
  notes_->setObjectName("metadata_notes");
  const auto notes = metadata.find("notes");
  if (notes != metadata.end()) notes_->setPlainText(QString::fromStdString(notes->second));
  form->addRow(tr("Notes"), notes_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  form->addRow(buttons);
}

ctab::Metadata MetadataDialog::metadata() const {
  ctab::Metadata m = original_;
  auto put = [&m](const std::string& key, const QString& value) {
    if (value.trimmed().isEmpty())
      m.erase(key);
    else
      m[key] = value.toStdString();
  };
  for (const auto& [key, edit] : fields_)
    put(key, edit->text());
  put("notes", notes_->toPlainText());
  return m;
}

}  // namespace studio
