// netan render: the paper's Fig. 2 for one stored snapshot, as a self-contained SVG.
//
// Layers, bottom to top: the box, grains (circles), polygons of the contact network shaded by
// size (3..7, 8+), contact-network edges centre to centre with stroke width proportional to
// F_n, and with --fstar the force network (F_n > f* <F_n>) in red; a legend on the right.
// The whole packing is drawn, <F_n> is over all its grain-grain contacts. y points up (SVG's
// y points down, so every y is flipped).
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <boost/program_options.hpp>
#include <iostream>
#include <optional>
#include <string>

#include "command_options.hpp"
#include "commands.hpp"
#include "gn/app/output.hpp"
#include "gn/core/error.hpp"
#include "gn/network/force_networks.hpp"
#include "gn/network/graph.hpp"
#include "gn/network/planar_faces.hpp"
#include "gn/network/polygon_census.hpp"
#include "gn/store/database.hpp"
#include "gn/store/snapshot_store.hpp"
#include "stored_packing.hpp"

namespace po = boost::program_options;

namespace gn::netan {
namespace {

constexpr double kScale = 40.0;         ///< pixels per grain diameter
constexpr double kMargin = 10.0;        ///< pixels around the box
constexpr double kLegendWidth = 170.0;  // room for the longest label, "F_n > f* <F_n>"
/// Stroke width of an edge carrying <F_n>, in d (so 0.5 d for 5 <F_n>).
constexpr double kEdgeWidthAtMean = 0.1;
/// Fill colours of polygon classes 3, 4, 5, 6, 7, 8+.
constexpr std::array<const char*, network::PolygonCounts::kClasses> kPolygonColours = {
    "#fde725", "#7ad151", "#22a884", "#2a788e", "#414487", "#440154"};

/// Maps packing coordinates to SVG pixels (y flipped).
struct View {
  double x0, y0, height;  ///< packing coordinates of the lower-left corner, drawing height
  double px(double x) const { return kMargin + (x - x0) * kScale; }
  double py(double y) const { return kMargin + (y0 + height - y) * kScale; }
};

std::string render_svg(const store::Snapshot& s, std::optional<double> fstar) {
  const network::Packing packing = packing_from_snapshot(s);
  const network::Graph graph = network::Graph::from_packing(packing);
  network::PlanarFaces faces(graph);
  faces.run();
  const double mean_fn = network::mean_normal_force(graph);

  double top = s.meta.box_height.value_or(0.0);
  for (int k = 0; k < packing.size(); ++k) top = std::max(top, packing.y[k] + packing.r[k]);
  const View view{0.0, 0.0, top};
  const double width = s.meta.box_width * kScale + 2 * kMargin;
  const double height = top * kScale + 2 * kMargin;
  std::string out;
  auto it = std::back_inserter(out);
  fmt::format_to(it,
                 "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                 "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0:.1f}\" height=\"{1:.1f}\" "
                 "viewBox=\"0 0 {0:.1f} {1:.1f}\">\n"
                 "<title>snapshot {2} (run {3}, seq {4}, Gamma {5}, phi {6:.4f})</title>\n"
                 "<rect x=\"0\" y=\"0\" width=\"{0:.1f}\" height=\"{1:.1f}\" fill=\"white\"/>\n",
                 width + kLegendWidth, height, s.meta.snapshot_id, s.meta.run_id, s.meta.seq,
                 s.meta.gamma, s.meta.phi);
  fmt::format_to(it,
                 "<rect class=\"box\" x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" "
                 "height=\"{:.2f}\" fill=\"none\" stroke=\"black\" stroke-width=\"1.5\"/>\n",
                 view.px(0.0), view.py(top), s.meta.box_width * kScale, top * kScale);

  out += "<g class=\"grains\" fill=\"#e6e6e6\" stroke=\"#9a9a9a\" stroke-width=\"0.6\">\n";
  for (int k = 0; k < packing.size(); ++k) {
    fmt::format_to(it, "<circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"{:.2f}\"/>\n",
                   view.px(packing.x[k]), view.py(packing.y[k]), packing.r[k] * kScale);
  }
  out += "</g>\n<g class=\"polygons\" fill-opacity=\"0.55\" stroke=\"none\">\n";
  for (std::size_t f = 0; f < faces.polygons().size(); ++f) {
    const int size = faces.polygons()[f].size;
    std::string points;
    // Unwrap along the walk with the edge vectors (minimum image in a periodic box).
    const auto nodes = faces.polygon_nodes(f);
    double x = packing.x[graph.grain(nodes[0])], y = packing.y[graph.grain(nodes[0])];
    for (std::size_t v = 0; v < nodes.size(); ++v) {
      fmt::format_to(std::back_inserter(points), "{}{:.2f},{:.2f}", v == 0 ? "" : " ", view.px(x),
                     view.py(y));
      const Vec2 d = network::centre_separation(packing, graph.grain(nodes[v]),
                                                graph.grain(nodes[(v + 1) % nodes.size()]));
      x += d.x();
      y += d.y();
    }
    fmt::format_to(it, "<polygon class=\"p{}\" fill=\"{}\" points=\"{}\"/>\n", std::min(size, 8),
                   kPolygonColours[network::PolygonCounts::class_of(size)], points);
  }
  auto edge_line = [&](const network::Edge& e, const char* cls, double w) {
    const int a = graph.grain(e.u);  // drawn from u along the (minimum-image) edge vector
    fmt::format_to(it,
                   "<line class=\"{}\" x1=\"{:.2f}\" y1=\"{:.2f}\" x2=\"{:.2f}\" y2=\"{:.2f}\" "
                   "stroke-width=\"{:.3f}\"/>\n",
                   cls, view.px(packing.x[a]), view.py(packing.y[a]), view.px(packing.x[a] + e.dx),
                   view.py(packing.y[a] + e.dy), w);
  };
  const double px_per_force = mean_fn > 0 ? kEdgeWidthAtMean * kScale / mean_fn : 0.0;
  out += "</g>\n<g class=\"contacts\" stroke=\"black\" stroke-linecap=\"round\">\n";
  for (const network::Edge& e : graph.edges()) edge_line(e, "contact", e.fn * px_per_force);
  out += "</g>\n";
  if (fstar) {
    out += "<g class=\"force-network\" stroke=\"#d62728\" stroke-linecap=\"round\">\n";
    for (const network::Edge& e : graph.edges()) {
      if (e.fn > *fstar * mean_fn) edge_line(e, "force", e.fn * px_per_force + 1.0);
    }
    out += "</g>\n";
  }

  // Legend: polygon classes, then the edge-width scale.
  const double lx = width + 5.0;
  out += "<g class=\"legend\" font-family=\"sans-serif\" font-size=\"12\">\n";
  fmt::format_to(it, "<text x=\"{:.1f}\" y=\"{:.1f}\">polygons</text>\n", lx, kMargin + 12.0);
  for (int c = 0; c < network::PolygonCounts::kClasses; ++c) {
    const double y = kMargin + 22.0 + 18.0 * c;
    fmt::format_to(it,
                   "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"14\" height=\"14\" fill=\"{}\" "
                   "fill-opacity=\"0.55\"/>\n<text x=\"{:.1f}\" y=\"{:.1f}\">{}{}</text>\n",
                   lx, y, kPolygonColours[c], lx + 20.0, y + 12.0, c + 3,
                   c + 3 == 8 ? "+ sides" : " sides");
  }
  const double ly = kMargin + 22.0 + 18.0 * network::PolygonCounts::kClasses + 10.0;
  fmt::format_to(it,
                 "<text x=\"{:.1f}\" y=\"{:.1f}\">edge width ∝ F_n</text>\n"
                 "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"30\" height=\"{:.2f}\" fill=\"black\"/>\n"
                 "<text x=\"{:.1f}\" y=\"{:.1f}\">&lt;F_n&gt;</text>\n",
                 lx, ly, lx, ly + 8.0, kEdgeWidthAtMean * kScale, lx + 36.0, ly + 14.0);
  if (fstar) {
    fmt::format_to(it,
                   "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"30\" height=\"3\" fill=\"#d62728\"/>\n"
                   "<text x=\"{:.1f}\" y=\"{:.1f}\">F_n &gt; {} &lt;F_n&gt;</text>\n",
                   lx, ly + 28.0, lx + 36.0, ly + 33.0, *fstar);
  }
  out += "</g>\n</svg>\n";
  return out;
}

}  // namespace

int render_command(int argc, char** argv) {
  RenderOptions o;
  const po::options_description opts = o.options();
  po::variables_map vm;
  if (!parse_options(
          argc, argv, opts,
          "Usage: netan render --db FILE --snapshot ID [--fstar X] [-o FILE.svg|-] [-q]\n"
          "Draws the packing (the paper's Fig. 2): grains, contact network (edge width "
          "proportional\nto F_n), polygons shaded by size, and with --fstar the force network.\n"
          "The SVG replaces the file whole (a failed render leaves no partial file); -o - writes\n"
          "it on standard output.\n\n",
          vm))
    return 0;
  o.validate();
  const std::string output =
      o.output.empty() ? fmt::format("snapshot_{}.svg", o.snapshot) : o.output;

  app::Output out(output);  // first: an unusable path is refused before the database is read
  store::Database db(o.db, store::OpenMode::ReadOnly);
  const store::Snapshot s = store::SnapshotStore(db).read(o.snapshot);
  out.write(render_svg(s, o.fstar));
  out.commit();
  if (!o.quiet && !out.is_stdout()) fmt::print(stderr, "wrote {}\n", out.name());
  return 0;
}

}  // namespace gn::netan
