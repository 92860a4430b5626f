// A long session (issue 24): 10,000 random strokes, class edits, undos and redos on the
// real Nao frames, in the editor's window with every view subscribed. The edits go to
// the document as the brush tools hand them over (the core's stroke sampling on a
// frame, then paintColours), class edits as the class editor makes them, undo and redo
// through the window's actions. Checked: the memory stays flat (the undo history holds
// changed cells only, and the process grows by about that and no more), and the table
// and classes equal, cell for cell, a replay of the same edits on the core alone whose
// undo is a replay from a checkpoint. The replay runs after the session, from its
// log, so that the memory measured is the editor's.
#include <cstdio>
#include <fstream>
#include <random>
#include <unistd.h>

#include <QAction>

#include "ctab/brush_sampling.h"
#include "ctab/class_edit.h"

#include "actions/editor_actions.h"
#include "document/editor_document.h"
#include "document/table_edit_command.h"
#include "studio_test_support.h"

using namespace studio;
using namespace studio::test;

namespace {

// One brush dab as the tools hand it to the document.
struct Dab {
  std::vector<ctab::Ycbcr> colours;
  int radius = 0;
  ctab::PaintOp op = ctab::PaintOp::Add;
  ctab::ClassBits classes = 0;
};

enum class ClassEditKind { Rename, Recolour, Add, Remove, Move };
struct ClassEdit {
  ClassEditKind kind = ClassEditKind::Rename;
  int bit = 0, to = 0;
  std::string name;
  ctab::Rgb colour;
};

// An edit that made one step of the history: a stroke (its dabs) or a class edit.
struct Step {
  std::vector<Dab> dabs;
  std::optional<ClassEdit> classEdit;
};

struct CoreState {
  ctab::ClassSet classes;
  ctab::ColorTable table;
};

// The core alone: a stroke is the core's paint() per dab; a class edit the core's
// mapping, carried into each cell with remapBits. Returns whether anything changed
// (the editor makes no step of an edit that changes nothing).
bool applyOnCore(CoreState& state, const Step& step) {
  if (step.classEdit) {
    const ClassEdit& e = *step.classEdit;
    ctab::Result<ctab::ClassMapping> mapping = ctab::Error{"?"};
    switch (e.kind) {
      case ClassEditKind::Rename:
        mapping = ctab::renameClass(state.classes, e.bit, e.name);
        break;
      case ClassEditKind::Recolour:
        mapping = ctab::recolourClass(state.classes, e.bit, e.colour);
        break;
      case ClassEditKind::Add:
        mapping = ctab::addClass(state.classes,
                                 {e.name, ctab::defaultColorFor(e.name, state.classes.size())});
        break;
      case ClassEditKind::Remove:
        mapping = ctab::removeClass(state.classes, e.bit);
        break;
      case ClassEditKind::Move: {
        std::vector<int> order;
        for (int i = 0; i < state.classes.size(); ++i)
          if (i != e.bit) order.push_back(i);
        order.insert(order.begin() + e.to, e.bit);
        mapping = ctab::reorderClasses(state.classes, order);
        break;
      }
    }
    if (!mapping || mapping->classes == state.classes) return false;
    for (std::uint32_t i = 0; i < std::uint32_t(ctab::kTableCells); ++i)
      state.table.setCell(i, ctab::remapBits(state.table.cell(i), mapping.value()));
    state.classes = mapping->classes;
    return true;
  }
  bool changed = false;
  for (const Dab& d : step.dabs)
    changed = !state.table.paint(d.colours, d.radius, d.op, d.classes).empty() || changed;
  return changed;
}

// The history on the core alone: the steps done, those undone (to redo), and a
// checkpoint every 100 steps; undo restores the checkpoint below and replays.
class CoreReplay {
 public:
  explicit CoreReplay(CoreState start) : state_(std::move(start)) {
    checkpoints_.push_back(state_);
  }
  const CoreState& state() const { return state_; }
  std::size_t done() const { return done_.size(); }
  std::size_t undone() const { return undone_.size(); }

  bool apply(Step step) {
    if (!applyOnCore(state_, step)) return false;
    done_.push_back(std::move(step));
    undone_.clear();
    checkpoint();
    return true;
  }
  void undo() {
    undone_.push_back(std::move(done_.back()));
    done_.pop_back();
    while (checkpoints_.size() > done_.size() / kEvery + 1)
      checkpoints_.pop_back();
    state_ = checkpoints_.back();
    for (std::size_t i = (checkpoints_.size() - 1) * kEvery; i < done_.size(); ++i)
      applyOnCore(state_, done_[i]);
  }
  void redo() {
    done_.push_back(std::move(undone_.back()));
    undone_.pop_back();
    applyOnCore(state_, done_.back());
    checkpoint();
  }

 private:
  static constexpr std::size_t kEvery = 100;
  void checkpoint() {
    if (done_.size() % kEvery == 0 && checkpoints_.size() == done_.size() / kEvery)
      checkpoints_.push_back(state_);
  }
  CoreState state_;
  std::vector<Step> done_, undone_;
  std::vector<CoreState> checkpoints_;  // checkpoints_[k]: after k * kEvery steps
};

std::size_t residentBytes() {
  std::ifstream statm("/proc/self/statm");
  std::size_t pages = 0, resident = 0;
  statm >> pages >> resident;
  return resident * static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
}

// What the document's history holds: the changed cells of every step, and the class
// sets before and after of class edits (the commands' own few bytes aside).
struct HistorySize {
  std::size_t bytes = 0, strokeBytes = 0;
  int strokeSteps = 0;
};
HistorySize historySize(QUndoStack* stack) {
  HistorySize size;
  for (int i = 0; i < stack->count(); ++i)
    if (const auto* c = dynamic_cast<const TableEditCommand*>(stack->command(i))) {
      const std::size_t cells = c->step().changes.capacity() * sizeof(ctab::CellChange);
      size.bytes += cells;
      if (c->step().classes) {
        size.bytes += 2 * sizeof(ctab::ClassSet) + 2 * 8 * sizeof(ctab::BaseClass);
      } else {
        size.strokeBytes += cells;
        ++size.strokeSteps;
      }
    }
  return size;
}
std::size_t historyBytes(QUndoStack* stack) {
  return historySize(stack).bytes;
}

// One edit of the session as the editor got it: a step to make (a stroke or a class
// edit, which the editor may refuse or find empty), an undo or a redo.
struct LoggedEdit {
  enum Kind { Edit, Undo, Redo } kind = Edit;
  Step step;
  bool accepted = true;  ///< a class edit the editor took
};

std::size_t logBytes(const std::vector<LoggedEdit>& log) {
  std::size_t bytes = log.capacity() * sizeof(LoggedEdit);
  for (const LoggedEdit& e : log) {
    bytes += e.step.dabs.capacity() * sizeof(Dab);
    for (const Dab& d : e.step.dabs)
      bytes += d.colours.capacity() * sizeof(ctab::Ycbcr);
  }
  return bytes;
}

// What the editor showed every 500 edits, for the replay to match.
struct Checkpoint {
  std::size_t edit;
  std::uint32_t crc;
  ctab::ClassSet classes;
  std::size_t index, count;  ///< the undo stack's
};

std::uint32_t tableCrc(const ctab::ColorTable& table) {
  std::uint32_t h = 2166136261u;  // FNV-1a over the cells
  for (std::uint32_t i = 0; i < std::uint32_t(ctab::kTableCells); ++i)
    h = (h ^ table.cell(i)) * 16777619u;
  return h;
}

ClassEdit randomClassEdit(const ctab::ClassSet& classes, std::mt19937& rng, int serial) {
  const int n = classes.size();
  ClassEdit e;
  e.kind = ClassEditKind(rng() % 5);
  e.bit = int(rng() % unsigned(n));
  e.to = int(rng() % unsigned(n));
  e.name = "class" + std::to_string(serial);
  e.colour = ctab::Rgb{std::uint8_t(rng()), std::uint8_t(rng()), std::uint8_t(rng())};
  if (e.kind == ClassEditKind::Remove && n <= 2) e.kind = ClassEditKind::Add;
  return e;
}

// The class edit as the class editor makes it.
ctab::Status applyClassEdit(EditorDocument& doc, const ClassEdit& e) {
  switch (e.kind) {
    case ClassEditKind::Rename:
      return doc.renameClass(e.bit, QString::fromStdString(e.name));
    case ClassEditKind::Recolour:
      return doc.recolourClass(e.bit, e.colour);
    case ClassEditKind::Add:
      return doc.addClass(QString::fromStdString(e.name));
    case ClassEditKind::Remove:
      return doc.removeClass(e.bit);
    case ClassEditKind::Move:
      return doc.moveClass(e.bit, e.to);
  }
  return {};
}

// A stroke of 1 to 4 dabs across a frame, each taking pixels with the core's brush
// sampling (as the image brush does), in a random class (now and then an ambiguous
// one), mode and colour radius.
std::vector<Dab> randomStroke(const ctab::ImageView& frame, int classCount, std::mt19937& rng) {
  auto pick = [&rng](int n) { return int(rng() % unsigned(n)); };
  ctab::DabOptions options;
  options.radius = 1 + pick(8);
  options.tolerance = 2 + pick(10);
  options.shape = pick(2) ? ctab::DabShape::Connected : ctab::DabShape::Disc;
  ctab::ClassBits classes = ctab::ClassBits(1u << pick(classCount));
  if (pick(10) == 0) classes |= ctab::ClassBits(1u << pick(classCount));
  const ctab::PaintOp ops[] = {ctab::PaintOp::Add, ctab::PaintOp::Add, ctab::PaintOp::SetExclusive,
                               ctab::PaintOp::Remove, ctab::PaintOp::Clear};
  const ctab::PaintOp op = ops[pick(5)];
  const int radius = pick(3);
  std::vector<Dab> dabs;
  double x = pick(frame.width), y = pick(frame.height);
  for (int d = 1 + pick(4); d > 0; --d) {
    const double nx = std::clamp(x + pick(41) - 20, 0.0, frame.width - 1.0);
    const double ny = std::clamp(y + pick(41) - 20, 0.0, frame.height - 1.0);
    dabs.push_back(Dab{ctab::coloursOf(frame, ctab::selectStroke(frame, x, y, nx, ny, options)),
                       radius, op, classes});
    x = nx;
    y = ny;
  }
  return dabs;
}

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kUnderAddressSanitizer = true;  // its quarantine holds freed memory back
#else
constexpr bool kUnderAddressSanitizer = false;
#endif

}  // namespace

class TestEditorLongSession : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { isolateSettings(); }

  void tenThousandEditsHoldMemoryFlatAndEndEqualToACoreReplay() {
    const QString folder = QStringLiteral(CTAB_SHARED_DIR "/data/bhuman2009-nao/frames");
    if (!QDir(folder).exists())
      QSKIP("needs the Nao frames of ../shared/data (bhuman2009-nao/frames); not found");
    auto windowOwner = showMainWindow();
    MainWindow& window = *windowOwner;
    QVERIFY(QTest::qWaitForWindowActive(&window));
    window.files()->setFixedRawFormat(RawFrameFormat{ctab::PixelFormat::YuyvMacroPixel, 320, 240});
    QVERIFY(window.openTable(sourcePath("resources/default.ctab")));
    window.openFrames({folder});
    QCOMPARE(window.frames()->fileCount(), 160);
    settle(window);
    EditorDocument& doc = *window.document();
    const CoreState start{doc.classes(), doc.content().table};

    // The session in the editor, logged. The core's replay comes after it, so that
    // the memory measured is the editor's (and the log's, which is counted).
    std::vector<LoggedEdit> log;
    std::vector<Checkpoint> seen;
    std::mt19937 rng(2024);
    auto pick = [&rng](int n) { return int(rng() % unsigned(n)); };
    const int kEdits = 10000;
    int stroke = 1000, names = 0;
    std::size_t rssAtWarmUp = 0, historyAtWarmUp = 0, logAtWarmUp = 0;
    for (int edit = 0; edit < kEdits; ++edit) {
      const int kind = pick(100);
      LoggedEdit logged;
      if (kind < 15 && doc.canUndo()) {
        window.editorActions()->undo->trigger();
        logged.kind = LoggedEdit::Undo;
      } else if (kind >= 15 && kind < 25 && doc.canRedo()) {
        window.editorActions()->redo->trigger();
        logged.kind = LoggedEdit::Redo;
      } else if (kind >= 25 && kind < 30) {
        logged.step.classEdit = randomClassEdit(doc.classes(), rng, ++names);
        logged.accepted = applyClassEdit(doc, *logged.step.classEdit).ok();
      } else {
        const Frame& frame = window.frames()->at(pick(window.frames()->fileCount()));
        logged.step.dabs = randomStroke(frame.view(), doc.classes().size(), rng);
        ++stroke;
        for (const Dab& d : logged.step.dabs)
          doc.paintColours(stroke, d.colours, d.radius, d.op, d.classes);
      }
      log.push_back(std::move(logged));
      if (edit % 100 == 99) settle(window);  // the views and the preview catch up
      if (edit % 500 == 499)
        seen.push_back(Checkpoint{std::size_t(edit), tableCrc(doc.content().table), doc.classes(),
                                  std::size_t(doc.undoStack()->index()),
                                  std::size_t(doc.undoStack()->count())});
      if (edit == 999) {
        rssAtWarmUp = residentBytes();
        historyAtWarmUp = historyBytes(doc.undoStack());
        logAtWarmUp = logBytes(log);
      }
    }
    settle(window);
    const std::size_t rss = residentBytes(), history = historyBytes(doc.undoStack()),
                      logged = logBytes(log);

    // The same edits on the core alone.
    CoreReplay core(start);
    int strokes = 0, classEdits = 0, undos = 0, redos = 0;
    std::size_t next = 0;
    for (std::size_t i = 0; i < log.size(); ++i) {
      const LoggedEdit& e = log[i];
      if (e.kind == LoggedEdit::Undo) {
        QVERIFY2(core.done() > 0, "the editor undid a step the core never made");
        core.undo();
        ++undos;
      } else if (e.kind == LoggedEdit::Redo) {
        QVERIFY2(core.undone() > 0, "the editor redid a step the core has not undone");
        core.redo();
        ++redos;
      } else {
        const bool stepped = core.apply(e.step);
        QVERIFY2(!stepped || !e.step.classEdit || e.accepted,
                 "the core took a class edit the editor refused");
        (e.step.classEdit ? classEdits : strokes) += stepped;
      }
      if (next < seen.size() && seen[next].edit == i) {
        const Checkpoint& c = seen[next++];
        QVERIFY2(
            c.crc == tableCrc(core.state().table),
            qPrintable(QString("the table differs from the core's after %1 edits").arg(i + 1)));
        QVERIFY(c.classes == core.state().classes);
        QCOMPARE(c.index, core.done());
        QCOMPARE(c.count, core.done() + core.undone());
      }
    }
    QCOMPARE(next, seen.size());
    QVERIFY(doc.content().table == core.state().table);
    QVERIFY(doc.classes() == core.state().classes);

    const double mib = 1 << 20;
    const double growth = (double(rss) - double(rssAtWarmUp)) / mib;
    const double historyGrowth = (double(history) - double(historyAtWarmUp)) / mib;
    const double logGrowth = (double(logged) - double(logAtWarmUp)) / mib;
    const int steps = doc.undoStack()->count();
    const HistorySize size = historySize(doc.undoStack());
    std::printf(
        "[ session ] %d edits: %d strokes, %d class edits, %d undos, %d redos; "
        "%d steps in the history, %.1f MiB: %.0f bytes a stroke (%d strokes), "
        "%.0f a class edit; resident memory %.1f MiB, %+.1f MiB from edit 1,000 to "
        "the end (the history %+.1f MiB, the test's log %+.1f MiB)\n",
        kEdits, strokes, classEdits, undos, redos, steps, history / mib,
        size.strokeSteps ? double(size.strokeBytes) / size.strokeSteps : 0.0, size.strokeSteps,
        steps > size.strokeSteps
            ? double(size.bytes - size.strokeBytes) / (steps - size.strokeSteps)
            : 0.0,
        rss / mib, growth, historyGrowth, logGrowth);
    std::fflush(stdout);
    // Flat: the process grows by what the history and the log hold, plus 8 MiB for the
    // commands' own bytes and the allocator's pages. A history that kept whole tables
    // (256 KiB a step) would grow by gigabytes; one that kept 2.7 KB of empty CDT room
    // in every step, as this one once did, by 17 MiB more.
    if (!kUnderAddressSanitizer)
      QVERIFY2(growth < historyGrowth + logGrowth + 8,
               qPrintable(QString("memory grew %1 MiB, the history %2 MiB and the log %3 MiB")
                              .arg(growth, 0, 'f', 1)
                              .arg(historyGrowth, 0, 'f', 1)
                              .arg(logGrowth, 0, 'f', 1)));
    window.document()->reset();
  }
};

QTEST_MAIN(TestEditorLongSession)
#include "test_editor_long_session.moc"
