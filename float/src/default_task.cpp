#include "gur/fast/task.hpp"

namespace gur::fast {

// Keep in sync with examples/peg-in-hole.json: a test parses that file and
// checks it equals this task, so the two cannot drift apart.
Task default_task() {
  Task t;
  t.name = "peg-in-hole";
  t.units = "mm";
  t.moving.vertices = {{-5, 0}, {5, 0}, {5, 40}, {-5, 40}};
  t.moving.eps.assign(t.moving.vertices.size(), 0.05);
  t.moving.eps_t.assign(t.moving.vertices.size(), 0.01);
  Polygon hole;
  hole.vertices = {{-30, -20}, {30, -20},   {30, 0},   {5.2, 0},
                   {5.2, -15}, {-5.2, -15}, {-5.2, 0}, {-30, 0}};
  hole.eps.assign(hole.vertices.size(), 0.05);
  hole.eps_t.assign(hole.vertices.size(), 0.01);
  t.statics.push_back(std::move(hole));
  return t;
}

}  // namespace gur::fast
