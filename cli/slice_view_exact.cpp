// The view of an exact C-slice (exact builds; gur_cli): what `gur slice`
// prints and draws of gur::exact's slice, beside slice_view.cpp's float one.
#include "gur/exact/slice.hpp"
#include "slice_view.hpp"

namespace gur::cli {

namespace fast = gur::fast;

SliceView view_of_exact(const fast::Task& task, const gur::exact::Slice& s) {
  namespace ex = gur::exact;
  SliceView v;
  v.task_name = task.name;
  v.path = "exact";
  v.phi = s.t.phi();
  v.t = s.t.str();
  for (const auto& c : s.candidates) {
    v.candidates.push_back(
        {fast::label(c.contact), c.contact.type, c.source.approx(), c.target.approx()});
  }
  for (const auto& p : s.pieces) {
    v.pieces.push_back(
        {labels(p.contacts), p.source, p.target, p.kind == ex::PieceKind::channel, false});
  }
  for (const auto& x : s.vertices)
    v.vertices.push_back({x.p.approx(), labels(x.contacts), x.isolated});
  for (const auto& c : s.cells) {
    v.cells.push_back({c.left_unbounded, c.right_unbounded, c.x_left.value, c.x_right.value,
                       c.bottom, c.top, c.y_bottom_left, c.y_bottom_right, c.y_top_left,
                       c.y_top_right, c.component});
  }
  for (const auto& a : s.free_adjacency) v.free_adjacency.push_back({a.a, a.b});
  v.free_components = s.free_components;
  v.contact_components = s.contact_components;
  return v;
}

}  // namespace gur::cli
