// Asks before a lossy conversion (an import or export in another team's format)
// what its policies should be: the same choices as ctab convert's --merge,
// --y-merge, --priority and --ambiguous, only those the conversion needs, with the
// count of cells they decide following each choice. For an export it also maps our
// classes onto the format's (--class-map and --drop): a class of ours without a
// counterpart there is a choice here, not a dead end.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <QDialog>

#include "ctab/class_set.h"
#include "ctab/formats/foreign_table.h"

class QComboBox;
class QDialogButtonBox;
class QFormLayout;
class QLabel;
class QListWidget;

namespace studio {

class ClassMapForm;

/// The policies a conversion can be given (the core's options).
struct ConversionPolicies {
  ctab::MergePolicy merge = ctab::MergePolicy::Union;
  ctab::YMergePolicy yMerge = ctab::YMergePolicy::Majority;
  /// Unasked until the dialog's box is chosen: a .c64 then keeps its sets, warned.
  ctab::AmbiguousPolicy ambiguous = ctab::AmbiguousPolicy::Unasked;
  /// Our class names, highest priority first (empty: the table's order).
  std::vector<std::string> priority;
  /// Export: each of our classes as one of the format's, or dropped.
  ctab::ForeignClassMap mapping;

  void applyTo(ctab::ImportOptions& options) const { options.merge = merge; }
  void applyTo(ctab::ExportOptions& options) const;
};

class ConversionDialog : public QDialog {
  Q_OBJECT
 public:
  /// The conversion run again with other policies: its report, or why it fails.
  using Rerun = std::function<ctab::Result<ctab::ConversionReport>(const ConversionPolicies&)>;

  /// @param first the conversion with the default policies: the controls shown are
  /// those of the policies that decided cells in it (when it failed, those the
  /// format can need)
  /// @param classes our classes, for the priority list and the class mapping
  /// @param exportSpec for an export in a format with classes of its own: its classes
  ConversionDialog(const QString& title, const QString& fileName,
                   const ctab::Result<ctab::ConversionReport>& first, const ctab::ClassSet& classes,
                   const ctab::ForeignSpec* exportSpec, Rerun rerun, QWidget* parent = nullptr);

  /// What the controls say (once accepted: what the user chose).
  const ConversionPolicies& policies() const { return policies_; }
  void accept() override;

 private:
  void rerun();
  void collectPolicies();
  void loadClassMap();
  /// The conversion's line of what its policies decided, or why it fails (and then
  /// no accepting).
  void showReport(const ctab::Result<ctab::ConversionReport>& report);
  QComboBox* addPolicyBox(QFormLayout* form, const char* name, const QString& label,
                          const QStringList& policies, const QString& tip);

  Rerun rerun_;
  ConversionPolicies policies_;
  QComboBox* merge_ = nullptr;
  QComboBox* yMerge_ = nullptr;
  QComboBox* ambiguous_ = nullptr;
  QListWidget* priority_ = nullptr;
  /// Per class of ours: the format's class it is written as (exports only).
  ClassMapForm* mapping_ = nullptr;
  const ctab::ForeignSpec* exportSpec_;
  QLabel* report_;
  QDialogButtonBox* buttons_;
};

}  // namespace studio
