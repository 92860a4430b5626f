// Asks before a lossy conversion (an import or export in another team's format)
// what its policies should be: the same choices as ctab convert's --merge,
// --y-merge, --priority and --ambiguous, only those the conversion needs, with the
// count of cells they decide following each choice.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <QDialog>

#include "ctab/class_set.h"
#include "ctab/formats/foreign_table.h"

class QComboBox;
class QDialogButtonBox;
class QLabel;
class QListWidget;

namespace studio {

/// The policies a conversion can be given (the core's options, without the mapping).
struct ConversionPolicies {
  ctab::MergePolicy merge = ctab::MergePolicy::Union;
  ctab::YMergePolicy yMerge = ctab::YMergePolicy::Majority;
  ctab::AmbiguousPolicy ambiguous = ctab::AmbiguousPolicy::Priority;
  /// Our class names, highest priority first (empty: the table's order).
  std::vector<std::string> priority;

  void applyTo(ctab::ImportOptions& options) const { options.merge = merge; }
  void applyTo(ctab::ExportOptions& options) const;
};

class ConversionDialog : public QDialog {
  Q_OBJECT
 public:
  /// The conversion run again with other policies: its report, or why it fails.
  using Rerun = std::function<ctab::Result<ctab::ConversionReport>(const ConversionPolicies&)>;

  /// @param first the report of the conversion with the default policies; the
  /// controls shown are those of the policies that decided cells in it.
  /// @param classes our classes, for the priority list
  ConversionDialog(const QString& title, const QString& fileName,
                   const ctab::ConversionReport& first, const ctab::ClassSet& classes, Rerun rerun,
                   QWidget* parent = nullptr);

  const ConversionPolicies& policies() const { return policies_; }

 private:
  void rerun();

  Rerun rerun_;
  ConversionPolicies policies_;
  QString fileName_;
  QComboBox* merge_ = nullptr;
  QComboBox* yMerge_ = nullptr;
  QComboBox* ambiguous_ = nullptr;
  QListWidget* priority_ = nullptr;
  QLabel* report_;
  QDialogButtonBox* buttons_;
};

}  // namespace studio
