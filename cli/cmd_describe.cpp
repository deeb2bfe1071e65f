// gur describe [FILE]: the features of a task (vertices, edges, normals,
// lengths, ε's) and all its basic contacts with their labels. With no FILE,
// the built-in peg-in-hole.
#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>

#include "commands.hpp"
#include "common.hpp"
#include "gur/fast/task.hpp"
#include "gur/io/format.hpp"
#include "gur/io/json.hpp"
#include "task_report.hpp"

namespace gur::cli {

using io::strf;

namespace {

using gur::fast::Contact;
using gur::fast::ContactType;
using gur::fast::EdgeFeature;
using gur::fast::Polygon;
using gur::fast::Task;
using gur::fast::VertexFeature;

struct DescribeOptions {
  std::string file;
  bool json = false;
};

std::string contact_text(const Contact& c) {
  if (c.type == ContactType::B) {
    return strf("vertex %u of A against edge %u of B%u", c.vertex, c.edge, c.object);
  }
  return strf("edge %u of A against vertex %u of B%u", c.edge, c.vertex, c.object);
}

void print_polygon(std::ostream& os, const Polygon& p) {
  os << "  vertex           x            y        eps      eps_t            h      gamma\n";
  for (std::size_t i = 0; i < p.size(); ++i) {
    const VertexFeature v = gur::fast::vertex_feature(p, i);
    os << strf("  v%-5u %12.6g %12.6g %10.4g %10.4g %12.6g %10.6f\n", v.index, v.p.x, v.p.y, v.eps,
               v.eps_t, v.h, v.gamma);
  }
  os << "  edge   from  to       length   normal psi            d      eps_e     eps_te  "
        "orientation\n";
  for (std::size_t j = 0; j < p.size(); ++j) {
    const EdgeFeature e = gur::fast::edge_feature(p, j);
    os << strf("  e%-5u v%-4u v%-4u %10.6g %12.6f %12.6g %10.4g %10.4g  %s\n", e.index, e.index,
               static_cast<unsigned>((e.index + 1) % p.size()), e.length, e.psi, e.d, e.eps,
               e.eps_t, e.orientation_bounded ? "bounded" : "UNBOUNDED (length <= 2 eps)");
  }
}

int run_describe(const DescribeOptions& o) {
  const auto loaded = load_task(o.file, std::cerr);
  if (!loaded) return kExitBadInput;
  const Task& t = loaded->task;
  const std::vector<Contact> contacts = gur::fast::enumerate_contacts(t);

  if (o.json) {
    std::cout << describe_json(t, loaded->source).dump(2) << '\n';
    return kExitOk;
  }

  std::cout << "task \"" << t.name << "\" (units: " << t.units << "), from " << loaded->source
            << "\n\n";
  std::cout << "moving object A (vertices in {T}): " << t.moving.size() << " vertices\n";
  print_polygon(std::cout, t.moving);
  for (std::size_t k = 0; k < t.statics.size(); ++k) {
    std::cout << "\nstatic object B" << k << " (vertices in {W}): " << t.statics[k].size()
              << " vertices\n";
    print_polygon(std::cout, t.statics[k]);
  }
  std::size_t type_a = 0;
  for (const Contact& c : contacts) type_a += c.type == ContactType::A ? 1 : 0;
  std::cout << "\nbasic contacts: " << contacts.size() << " (" << type_a << " type-A, "
            << contacts.size() - type_a << " type-B)\n";
  for (const Contact& c : contacts) {
    std::cout << strf("  %-16s %s\n", gur::fast::label(c).c_str(), contact_text(c).c_str());
  }
  return kExitOk;
}

}  // namespace

Command add_describe(CLI::App& parent) {
  auto o = std::make_shared<DescribeOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "describe",
      "Show a task's features (vertices, edges, outward normals, lengths, eps) and all its basic "
      "contacts with their labels. With no FILE, the built-in peg-in-hole task.");
  cmd->add_option("FILE", o->file,
                  "Task file (gur-task/1), or - for standard input; default: the built-in "
                  "peg-in-hole (examples/peg-in-hole.json)");
  add_json_flag(*cmd, o->json);
  return {cmd, [o] { return run_describe(*o); }};
}

}  // namespace gur::cli
