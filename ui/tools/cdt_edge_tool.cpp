#include "tools/cdt_edge_tool.h"

#include <cmath>

#include "document/editor_document.h"
#include "tools/brush_state.h"
#include "tools/image_brush_tool.h"

namespace studio {
namespace {
constexpr double kGrabPixels = 5.0;  // how near the pointer must be to an edge
constexpr double kValuesPerCell = 256.0 / ctab::kTableSide;

// An edge's position in cell coordinates: a low side at its first value, a high side
// just past its last, so that the outline encloses the values it holds.
double edgePosition(const ctab::CdtRect& r, ctab::CdtEdge edge) {
  switch (edge) {
    case ctab::CdtEdge::CbMin:
      return r.cbMin / kValuesPerCell;
    case ctab::CdtEdge::CbMax:
      return (r.cbMax + 1) / kValuesPerCell;
    case ctab::CdtEdge::CrMin:
      return r.crMin / kValuesPerCell;
    case ctab::CdtEdge::CrMax:
      return (r.crMax + 1) / kValuesPerCell;
  }
  return 0;
}
}  // namespace

CdtEdgeTool::CdtEdgeTool(EditorDocument* document, BrushState* brush, CanvasTool* painter,
                         QObject* parent)
    : QObject(parent), document_(document), brush_(brush), painter_(painter) {}

std::optional<CdtEdgeTool::Grab> CdtEdgeTool::edgeAt(const CanvasEvent& e) const {
  const ctab::ColorDetectionTable* cdt = document_->cdt();
  if (!cdt) return std::nullopt;
  const double tolerance = kGrabPixels * e.unitsPerPixel;
  const int level = ctab::cdtLevelOfCellY(level_);
  const int n = cdt->classes().size();
  for (int pass = 0; pass < 2; ++pass)
    for (int c = 0; c < n; ++c) {
      const bool chosen = (brush_->classes() >> c) & 1u;
      if (chosen != (pass == 0)) continue;
      const auto& r = cdt->rect(c, level);
      if (!r) continue;
      const double x = e.pos.x(), y = e.pos.y();
      const double left = edgePosition(*r, ctab::CdtEdge::CbMin);
      const double right = edgePosition(*r, ctab::CdtEdge::CbMax);
      const double bottom = edgePosition(*r, ctab::CdtEdge::CrMin);
      const double top = edgePosition(*r, ctab::CdtEdge::CrMax);
      const bool alongCb = x > left - tolerance && x < right + tolerance;
      const bool alongCr = y > bottom - tolerance && y < top + tolerance;
      if (alongCr && std::abs(x - left) <= tolerance) return Grab{c, ctab::CdtEdge::CbMin};
      if (alongCr && std::abs(x - right) <= tolerance) return Grab{c, ctab::CdtEdge::CbMax};
      if (alongCb && std::abs(y - bottom) <= tolerance) return Grab{c, ctab::CdtEdge::CrMin};
      if (alongCb && std::abs(y - top) <= tolerance) return Grab{c, ctab::CdtEdge::CrMax};
    }
  return std::nullopt;
}

Qt::CursorShape CdtEdgeTool::cursorAt(const CanvasEvent& e) const {
  const auto grab = edgeAt(e);
  if (!grab) return painter_->cursorAt(e);
  const bool cb = grab->edge == ctab::CdtEdge::CbMin || grab->edge == ctab::CdtEdge::CbMax;
  return cb ? Qt::SizeHorCursor : Qt::SizeVerCursor;
}

void CdtEdgeTool::press(const CanvasEvent& e) {
  grab_ = (e.modifiers & Qt::AltModifier) ? std::nullopt : edgeAt(e);
  delegated_ = !grab_;
  if (delegated_) {
    painter_->press(e);
    return;
  }
  stroke_ = nextStrokeNumber();
}

void CdtEdgeTool::move(const CanvasEvent& e) {
  if (delegated_)
    painter_->move(e);
  else if (grab_)
    drag(e);
}

void CdtEdgeTool::release(const CanvasEvent& e) {
  if (delegated_)
    painter_->release(e);
  else if (grab_)
    drag(e);
  grab_.reset();
  delegated_ = false;
}

void CdtEdgeTool::drag(const CanvasEvent& e) {
  const ctab::ColorDetectionTable* cdt = document_->cdt();
  if (!cdt) return;  // e.g. undone out of CDT mode mid-drag
  const int level = ctab::cdtLevelOfCellY(level_);
  const auto& current = cdt->rect(grab_->classIndex, level);
  if (!current) return;
  const bool cb = grab_->edge == ctab::CdtEdge::CbMin || grab_->edge == ctab::CdtEdge::CbMax;
  const bool high = grab_->edge == ctab::CdtEdge::CbMax || grab_->edge == ctab::CdtEdge::CrMax;
  // The nearest boundary between two 8-bit values; a high side's value is the one
  // below the boundary.
  const int boundary = static_cast<int>(std::lround((cb ? e.pos.x() : e.pos.y()) * kValuesPerCell));
  const ctab::CdtRect moved = ctab::moveEdge(*current, grab_->edge, high ? boundary - 1 : boundary);
  document_->setCdtRect(stroke_, grab_->classIndex, level, moved);
}

}  // namespace studio
