// The document's per-table histories against the obvious model of them, on many
// random sequences of edits: painting, class edits (which change every table and
// are linked across the histories), copies between tables, table switches, undo and
// redo. Whatever the sequence, every table's cells name only existing classes;
// undoing everything everywhere gives back the opened document exactly, and redoing
// everything up to where each table was the edited one.
#include <random>

#include <QTest>
#include <QUndoStack>

#include "ctab/table_document.h"

#include "document/editor_document.h"

using namespace studio;

namespace {

struct Snapshot {
  ctab::ClassSet classes;
  std::vector<ctab::ColorTable> tables;
  bool operator==(const Snapshot& o) const { return classes == o.classes && tables == o.tables; }
};

Snapshot snapshot(const EditorDocument& doc) {
  Snapshot s{doc.classes(), {}};
  for (int i = 0; i < doc.tableCount(); ++i)
    s.tables.push_back(doc.tableContent(i).table);
  return s;
}

std::vector<int> indices(EditorDocument& doc) {
  std::vector<int> at;
  for (int t = 0; t < doc.tableCount(); ++t) {
    doc.setCurrentTable(t);
    at.push_back(doc.undoStack()->index());
  }
  return at;
}

// Undoes to the start of every history, or redoes up to `targets`, as a user would:
// a linked step waits until it is the last (next) step of every table, so the tables
// are visited in turns until none moves.
void stepAll(EditorDocument& doc, bool undoing, const std::vector<int>& targets = {}) {
  for (bool moved = true; moved;) {
    moved = false;
    for (int t = 0; t < doc.tableCount(); ++t) {
      doc.setCurrentTable(t);
      const int target = undoing ? 0 : targets[static_cast<std::size_t>(t)];
      while (undoing ? doc.undoStack()->index() > target && doc.canUndo()
                     : doc.undoStack()->index() < target && doc.canRedo()) {
        undoing ? doc.undo() : doc.redo();
        moved = true;
      }
    }
  }
}

}  // namespace

class TestDocumentHistories : public QObject {
  Q_OBJECT
 private slots:
  void randomEditsUndoAndRedoExactly() {
    for (unsigned seed = 1; seed <= 40; ++seed) {
      std::mt19937 rng(seed);
      auto pick = [&rng](int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng); };
      ctab::TableSet set;
      for (const char* name : {"top", "bottom", "spare"}) {
        ctab::NamedTable t{name, ctab::ColorTable(), {}};
        for (int i = 0; i < 200; ++i)
          (void)t.table.setCell(static_cast<std::uint32_t>(pick(ctab::kTableCells)),
                                ctab::ClassBits(1u << pick(set.classes.size())));
        set.tables.push_back(std::move(t));
      }
      EditorDocument doc;
      doc.resetSet(set, QString());
      const Snapshot opened = snapshot(doc);
      int stroke = 0, names = 0;
      for (int step = 0; step < 60; ++step) {
        const int n = doc.classes().size();
        switch (pick(9)) {
          case 0:
            doc.setCurrentTable(pick(doc.tableCount()));
            break;
          case 1:
          case 2: {
            std::vector<std::uint32_t> cells;
            for (int i = 0; i < 30; ++i)
              cells.push_back(static_cast<std::uint32_t>(pick(ctab::kTableCells)));
            const auto op = static_cast<ctab::PaintOp>(pick(4));
            doc.paintCells(++stroke, cells, op, ctab::ClassBits(1u << pick(n)));
            break;
          }
          case 3:
            (void)doc.moveClass(pick(n), pick(n));
            break;
          case 4:
            if (n < ctab::kMaxClasses) (void)doc.addClass(QString("added%1").arg(++names));
            break;
          case 5:
            if (n > 2) (void)doc.removeClass(pick(n));
            break;
          case 6:
            (void)doc.renameClass(pick(n), QString("renamed%1").arg(++names));
            break;
          case 7: {
            const int from = pick(doc.tableCount());
            if (from == doc.currentTable()) break;
            const std::string name = doc.classes().at(pick(n)).name;
            (void)doc.copyClassesFrom(
                doc.tableContent(from), "other", {name},
                pick(2) ? ctab::ClassCopyMode::Replace : ctab::ClassCopyMode::Add);
            break;
          }
          case 8:
            pick(2) ? doc.undo() : doc.redo();
            break;
        }
        for (int t = 0; t < doc.tableCount(); ++t)
          QVERIFY2(ctab::unknownBits(doc.tableContent(t)) == 0,
                   qPrintable(QString("seed %1 step %2 table %3").arg(seed).arg(step).arg(t)));
      }
      const Snapshot edited = snapshot(doc);
      const std::vector<int> at = indices(doc);  // redo tails stay beyond these
      stepAll(doc, true);
      for (int t = 0; t < doc.tableCount(); ++t) {
        doc.setCurrentTable(t);
        QVERIFY2(!doc.undoStack()->canUndo(), qPrintable(QString("seed %1: stuck").arg(seed)));
      }
      QVERIFY2(snapshot(doc) == opened, qPrintable(QString("seed %1: undo all").arg(seed)));
      QVERIFY(!doc.isModified());
      stepAll(doc, false, at);
      QVERIFY2(indices(doc) == at, qPrintable(QString("seed %1: redo stuck").arg(seed)));
      QVERIFY2(snapshot(doc) == edited, qPrintable(QString("seed %1: redo all").arg(seed)));
    }
  }
};

QTEST_MAIN(TestDocumentHistories)
#include "test_document_histories.moc"
