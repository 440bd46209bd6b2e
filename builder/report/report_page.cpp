// The page: a summary of the figures that decide whether the family is usable, then the
// pictures and tables behind them. Pictures first hold the eye; numbers are in the tables.
#include "report/report_page.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "report/chart.h"
#include "report/colour_map.h"
#include "report/mesh_view.h"
#include "util/atomic_file.h"
#include "util/input_error.h"

namespace isoquad::report {
namespace fs = std::filesystem;
namespace {

// Bars in blue; red where a value misses its target; grey for what the ROM leaves out.
const Rgb kBlue{70, 110, 170}, kRed{205, 50, 40}, kDark{40, 40, 50}, kGreyBar{185, 185, 190}, kOrange{230, 120, 40};

std::string esc(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '&') o += "&amp;";
    else if (c == '"') o += "&quot;";
    else o += c;
  }
  return o;
}

std::string fmt(double v, const char* f = "%.4g") {
  if (std::isnan(v)) return "&ndash;";
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

std::string bytesText(double b) {
  char s[32];
  if (b >= 1 << 30) std::snprintf(s, sizeof s, "%.2f GB", b / double(1 << 30));
  else std::snprintf(s, sizeof s, "%.0f MB", b / double(1 << 20));
  return s;
}

Rgb sjColour(double sj) { return colourAt(ColourMap::Quality, sj); }

class Pictures {
 public:
  explicit Pictures(std::string dir) : dir_(std::move(dir)) {}
  std::string add(const std::string& name, const Image& im) {
    writePng(im, (fs::path(dir_) / name).string());
    written.push_back({name, im.width, im.height});
    return name;
  }
  std::vector<PagePicture> written;

 private:
  std::string dir_;
};

// A chart over instances 1..n (the rows of params.csv in the quads folder).
Chart instanceChart(size_t n) {
  Chart c;
  c.x_min = 0.4, c.x_max = double(n) + 0.6, c.integer_x = true;
  return c;
}

Series bars(const std::vector<double>& y, Rgb colour, double x0 = 1) {
  Series s;
  for (size_t i = 0; i < y.size(); ++i) s.x.push_back(x0 + double(i)), s.y.push_back(y[i]);
  s.colour = colour;
  return s;
}

Series dots(const std::vector<double>& y, Rgb colour, double x0 = 1) {
  Series s = bars(y, colour, x0);
  s.kind = Series::Kind::Dots;
  return s;
}

std::string figure(const std::string& file, const PagePicture& p, const std::string& caption) {
  return "<figure><img src=\"" + esc(file) + "\" width=\"" + std::to_string(p.width) + "\" height=\"" +
         std::to_string(p.height) + "\" alt=\"" + esc(caption) + "\"><figcaption>" + caption + "</figcaption></figure>\n";
}

std::string legend(ColourMap map, const std::string& lo, const std::string& hi, const std::string& what) {
  return "<div class=\"legend\"><span>" + lo + "</span><span class=\"bar\" style=\"background:" + cssGradient(map) +
         "\"></span><span>" + hi + "</span> <span class=\"what\">" + what + "</span></div>\n";
}

std::string key(Rgb c, const std::string& what) {
  return "<span class=\"key\" style=\"background:" + cssColour(c) + "\"></span>" + what;
}

struct Tile {
  std::string label, value, note;
  int state = 0;  // 1 met, -1 missed, 0 no target
};

}  // namespace

std::vector<PagePicture> writeReportPage(const ReportData& d, const std::string& out_dir, const PageExtras& extras,
                                         const ReportTargets& targets) {
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (!fs::is_directory(out_dir)) throw InputError(out_dir, "cannot create the report folder" + (ec ? " (" + ec.message() + ")" : ""));
  Pictures pics(out_dir);
  auto pic = [&](const std::string& name) {
    for (const auto& p : pics.written)
      if (p.file == name) return p;
    return PagePicture{};
  };
  const size_t n = d.rows.size();
  const InstanceRow& ref = d.rows[d.reference];
  const InstanceRow& worst = d.rows[d.worst];
  const std::string unit = d.rom && !d.rom->length_unit.empty() ? " " + d.rom->length_unit : "";

  // --- 3D pictures: one camera for the reference and the worst instance, so they compare.
  const ViewAngles view;
  // Arcs coloured by the rank of their count among the distinct counts, so that every count
  // gets a colour of its own even when most are close together.
  std::vector<int> counts;
  for (const auto& a : d.layout.arcs) counts.push_back(a.count);
  std::sort(counts.begin(), counts.end());
  counts.erase(std::unique(counts.begin(), counts.end()), counts.end());
  auto countColour = [&](int count) {
    const size_t rank = size_t(std::lower_bound(counts.begin(), counts.end(), count) - counts.begin());
    return colourAt(ColourMap::Viridis, counts.size() > 1 ? double(rank) / double(counts.size() - 1) : 0.5);
  };
  std::vector<Rgb> arc_colours;
  for (const auto& a : d.layout.arcs) arc_colours.push_back(countColour(a.count));
  pics.add("layout.png", drawLayout(d.reference_mesh, d.layout, arc_colours, frameMesh(d.reference_mesh, 900, 620, view)));
  QuadMesh both = d.reference_mesh;
  both.positions.insert(both.positions.end(), d.worst_mesh.positions.begin(), d.worst_mesh.positions.end());
  const Camera pair = frameMesh(both, 600, 460, view);
  std::vector<Rgb> ref_colours, worst_colours;
  for (double sj : d.reference_sj) ref_colours.push_back(sjColour(sj));
  for (double sj : d.worst_sj) worst_colours.push_back(sjColour(sj));
  pics.add("reference.png", drawQuadMesh(d.reference_mesh, ref_colours, pair));
  pics.add("worst.png", drawQuadMesh(d.worst_mesh, worst_colours, pair));
  // The worst quad close up: ten typical quad edges around it.
  const size_t worst_quad = size_t(std::min_element(d.worst_sj.begin(), d.worst_sj.end()) - d.worst_sj.begin());
  if (!d.worst_sj.empty()) {
    // Only the quads near it, so no other part of the surface stands in front.
    const double radius = 10 * std::max(medianEdgeLength(d.worst_mesh), 1e-12);
    QuadMesh near = d.worst_mesh;
    near.quads.clear(), near.triangles.clear();
    std::vector<Rgb> near_colours;
    long highlight = -1;
    for (size_t q : quadsNear(d.worst_mesh, worst_quad, radius)) {
      if (q == worst_quad) highlight = long(near.quads.size());
      near.quads.push_back(d.worst_mesh.quads[q]), near_colours.push_back(worst_colours[q]);
    }
    pics.add("worst_close_up.png",
             drawQuadMesh(near, near_colours, frameCloseUp(d.worst_mesh, worst_quad, 1.1 * radius, 460, 460, view), highlight));
  }

  // --- Quality distributions, pooled over the family; the worst instance as a line.
  {
    const int bins = 50;
    Chart c;
    c.x_min = 0, c.x_max = 1, c.log_y = true;
    std::vector<double> fam = histogram(d.sj, 0, 1, bins), w = histogram(d.worst_sj, 0, 1, bins);
    Series s, l;
    for (int b = 0; b < bins; ++b) {
      const double x = (b + 0.5) / bins;
      s.x.push_back(x), s.y.push_back(100 * fam[size_t(b)] / std::max<double>(1, double(d.sj.size())));
      s.colours.push_back(x < targets.sj_min ? kRed : kBlue);
      l.x.push_back(x), l.y.push_back(100 * w[size_t(b)] / std::max<double>(1, double(d.worst_sj.size())));
    }
    s.bar_width = 1.0 / bins;
    l.kind = Series::Kind::Dots, l.colour = kDark;
    c.series = {s, l};
    pics.add("scaled_jacobian.png", drawChart(c));
  }
  double dev_max = 0;
  for (double a : d.angle_dev) dev_max = std::max(dev_max, a);
  const double dev_hi = std::max(10.0, std::ceil(dev_max / 10) * 10);
  {
    const int bins = int(std::min(60.0, dev_hi));
    Chart c;
    c.x_min = 0, c.x_max = dev_hi, c.log_y = true;
    std::vector<double> fam = histogram(d.angle_dev, 0, dev_hi, bins);
    Series s;
    for (int b = 0; b < bins; ++b) {
      s.x.push_back((b + 0.5) * dev_hi / bins);
      s.y.push_back(100 * fam[size_t(b)] / std::max<double>(1, double(d.angle_dev.size())));
    }
    s.bar_width = dev_hi / bins, s.colour = kBlue;
    c.series = {s};
    pics.add("angle_deviation.png", drawChart(c));
  }
  // --- Per instance: minimum and mean scaled Jacobian, distance to the input, meshing time.
  std::vector<double> sj_min, sj_mean, dmax, dmean, secs, loo_rms, loo_max;
  std::vector<Rgb> sj_colours, dist_colours;
  bool have_distance = false, have_seconds = false, have_loo = false;
  for (const auto& r : d.rows) {
    sj_min.push_back(r.quality.sj_min), sj_mean.push_back(r.quality.sj_mean);
    sj_colours.push_back(r.quality.sj_min < targets.sj_min ? kRed : kBlue);
    dist_colours.push_back(r.distance_max > targets.distance_max ? kRed : kBlue);
    dmax.push_back(100 * r.distance_max), dmean.push_back(100 * r.distance_mean), secs.push_back(r.seconds);
    loo_rms.push_back(r.loo_rms), loo_max.push_back(r.loo_max);
    have_distance |= !std::isnan(r.distance_max), have_seconds |= !std::isnan(r.seconds), have_loo |= !std::isnan(r.loo_rms);
  }
  {
    Chart c = instanceChart(n);
    c.y_min = 0, c.y_max = 1, c.y_lines = {targets.sj_min};
    Series mean = dots(sj_mean, kDark), mins = bars(sj_min, kBlue);
    mins.colours = sj_colours, mins.bar_width = 0.7;
    c.series = {mins, mean};
    pics.add("instances_quality.png", drawChart(c));
  }
  if (have_distance) {
    Chart c = instanceChart(n);
    c.y_lines = {100 * targets.distance_max};
    Series a = bars(dmax, kBlue), b = dots(dmean, kDark);
    a.bar_width = 0.7, a.colours = dist_colours;
    c.series = {a, b};
    pics.add("instances_distance.png", drawChart(c));
  }
  if (have_seconds) {
    Chart c = instanceChart(n);
    Series a = bars(secs, kBlue);
    a.bar_width = 0.7;
    c.series = {a};
    pics.add("instances_time.png", drawChart(c));
  }

  // --- The ROM: spectrum, energy, leave-one-out per mode and per instance, validation.
  double diag = 1;
  if (d.rom) {
    const rom::Rom& m = *d.rom;
    diag = m.errors.bbox_diagonal > 0 ? m.errors.bbox_diagonal : 1;
    const int K = m.modeCount();
    const Eigen::Index ns = m.singular_values.size();
    const double N = double(m.vertexCount()), snaps = double(std::max<Eigen::Index>(1, m.training.points.rows()));
    {
      Chart c;
      c.x_min = 0.4, c.x_max = double(ns) + 0.6, c.log_y = true, c.integer_x = true;
      Series s;
      for (Eigen::Index k = 0; k < ns; ++k) {
        s.x.push_back(double(k + 1)), s.y.push_back(m.singular_values(k));
        s.colours.push_back(k < K ? kBlue : kGreyBar);
      }
      s.bar_width = 0.7;
      c.series = {s};
      pics.add("singular_values.png", drawChart(c));
    }
    {
      // Energy left out by the first k modes, 1 - sum_{j<=k} s_j^2 / sum s_j^2 (log): what
      // more modes would add.
      Chart c;
      c.x_min = 0.4, c.x_max = double(ns) + 0.6, c.log_y = true, c.integer_x = true;
      const double total = m.singular_values.squaredNorm();
      Series s;
      s.kind = Series::Kind::Line, s.colour = kBlue;
      Series p = s;
      p.kind = Series::Kind::Dots;
      double cum = 0;
      for (Eigen::Index k = 0; k < ns; ++k) {
        cum += m.singular_values(k) * m.singular_values(k);
        s.x.push_back(double(k + 1)), s.y.push_back(total > 0 ? 1 - cum / total : NAN);
        p.x.push_back(double(k + 1)), p.y.push_back(total > 0 ? 1 - cum / total : NAN);
        p.colours.push_back(k < K ? kBlue : kGreyBar);
      }
      c.series = {s, p};
      pics.add("energy.png", drawChart(c));
    }
    {
      // Per mode, in length units per vertex: the mode's spread over the snapshots
      // (s_k / sqrt(n N)) and its leave-one-out coefficient error (loo_k / sqrt(N)); the
      // coefficients are lengths along unit vectors of R^3N, so dividing by sqrt(N) gives
      // the RMS vertex displacement.
      Chart c;
      c.x_min = 0.4, c.x_max = double(K) + 0.6, c.log_y = true, c.integer_x = true;
      Series spread, loo;
      for (int k = 0; k < K; ++k) {
        spread.x.push_back(k + 1), spread.y.push_back(m.singular_values(k) / std::sqrt(snaps * N));
        loo.x.push_back(k + 1), loo.y.push_back(m.interpolants[size_t(k)].loo_rms / std::sqrt(N));
      }
      spread.colour = kGreyBar, spread.bar_width = 0.7;
      loo.kind = Series::Kind::Dots, loo.colour = kOrange;
      c.series = {spread, loo};
      pics.add("loo_modes.png", drawChart(c));
    }
    if (have_loo) {
      Chart c = instanceChart(n);
      Series a = bars(loo_rms, kOrange), b = dots(loo_max, kDark);
      a.bar_width = 0.7;
      c.series = {a, b};
      pics.add("loo_instances.png", drawChart(c));
    }
    if (d.validation && !d.validation->rms.empty()) {
      Chart c = instanceChart(d.validation->rms.size());
      Series a = bars(d.validation->rms, kOrange), b = dots(d.validation->max, kDark);
      a.bar_width = 0.7;
      c.series = {a, b};
      pics.add("validation.png", drawChart(c));
    }
  }

  // --- Summary tiles.
  double worst_dist = NAN;
  size_t worst_dist_row = 0, inverted = 0;
  double worst_mean = INFINITY;
  for (size_t i = 0; i < n; ++i) {
    inverted += d.rows[i].quality.inverted;
    worst_mean = std::min(worst_mean, d.rows[i].quality.sj_mean);
    if (!std::isnan(d.rows[i].distance_max) && !(d.rows[i].distance_max <= worst_dist)) worst_dist = d.rows[i].distance_max, worst_dist_row = i;
  }
  std::vector<Tile> tiles;
  tiles.push_back({"instances", std::to_string(n), d.failed.empty() ? "all meshed" : std::to_string(d.failed.size()) + " failed",
                   d.failed.empty() ? 1 : -1});
  tiles.push_back({"quads per instance", std::to_string(ref.quality.quads),
                   std::to_string(ref.vertices) + " vertices, " + fmt(100 * ref.quality.pure_quad_ratio, "%.4g") + " % quads",
                   ref.quality.pure_quad_ratio == 1 ? 1 : -1});
  tiles.push_back({"worst scaled Jacobian", fmt(worst.quality.sj_min, "%.3f"), "instance " + std::to_string(d.worst + 1) + " (" + esc(worst.obj) + "); target &ge; " + fmt(targets.sj_min),
                   worst.quality.sj_min >= targets.sj_min ? 1 : -1});
  tiles.push_back({"lowest mean scaled Jacobian", fmt(worst_mean, "%.3f"), "target &ge; " + fmt(targets.sj_mean), worst_mean >= targets.sj_mean ? 1 : -1});
  tiles.push_back({"inverted quads", std::to_string(inverted), "over the family", inverted == 0 ? 1 : -1});
  tiles.push_back({"largest angle deviation", fmt(dev_max, "%.1f") + "&deg;", "from 90&deg;, any corner of any quad", 0});
  if (!std::isnan(worst_dist))
    tiles.push_back({"largest distance to the input", fmt(100 * worst_dist, "%.3f") + " %",
                     "of the bbox diagonal, instance " + std::to_string(worst_dist_row + 1) + "; target &le; " + fmt(100 * targets.distance_max) + " %",
                     worst_dist <= targets.distance_max ? 1 : -1});
  if (d.rom) {
    const auto& e = d.rom->errors;
    tiles.push_back({"ROM modes", std::to_string(d.rom->modeCount()), "captured energy " + fmt(100 * e.captured_energy, "%.6g") + " %", 0});
    tiles.push_back({"leave-one-out error", fmt(e.loo_rms_length, "%.3g") + unit + " RMS",
                     "max " + fmt(e.loo_max_length, "%.3g") + unit + "; " + fmt(100 * e.loo_rms_length / diag, "%.3g") + " / " +
                         fmt(100 * e.loo_max_length / diag, "%.3g") + " % of the diagonal", 0});
    if (d.validation)
      tiles.push_back({"validation error", fmt(d.validation->rms_all, "%.3g") + unit + " RMS",
                       std::to_string(d.validation->rms.size()) + " held-out instances, max " + fmt(d.validation->max_all, "%.3g") + unit, 0});
  }
  double total = extras.total_seconds;
  if (std::isnan(total) && !d.build.is_null()) {
    total = 0;
    for (const auto& s : d.build.value("stages", nlohmann::json::array())) total += s.value("seconds", 0.0);
  }
  double peak = double(extras.peak_memory_bytes);
  if (!(peak > 0) && !d.build.is_null()) peak = d.build.value("peak_memory_bytes", 0.0);
  if (!std::isnan(total)) tiles.push_back({"build time", fmt(total, "%.1f") + " s", peak > 0 ? "peak memory " + bytesText(peak) : "", 0});

  // --- The page.
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>isoquad report: " << esc(d.family)
    << "</title>\n<style>\n"
       "body{font:14px/1.45 system-ui,sans-serif;color:#222;margin:24px auto;max-width:1240px;padding:0 16px}\n"
       "h1{font-size:22px;margin:0 0 4px}h2{font-size:17px;margin:28px 0 8px;border-bottom:1px solid #ddd}\n"
       ".sub{color:#555;margin-bottom:14px}.tiles{display:flex;flex-wrap:wrap;gap:10px}\n"
       ".tile{border:1px solid #ddd;border-left:6px solid #bbb;padding:6px 10px;min-width:170px;border-radius:3px}\n"
       ".tile.ok{border-left-color:#3a9a4a}.tile.bad{border-left-color:#c8322c;background:#fdf1f0}\n"
       ".tile b{display:block;font-size:20px}.tile small{color:#555}\n"
       "figure{display:inline-block;margin:6px 12px 6px 0;vertical-align:top}figcaption{color:#444;max-width:600px;font-size:13px}\n"
       ".legend{display:flex;align-items:center;gap:6px;font-size:13px;margin:2px 0 6px}\n"
       ".legend .bar{display:inline-block;width:220px;height:12px;border:1px solid #999}.legend .what{color:#555}\n"
       ".key{display:inline-block;width:12px;height:12px;margin:0 4px -1px 10px;border:1px solid #888}\n"
       "table{border-collapse:collapse;font-size:12.5px}td,th{padding:2px 7px;border-bottom:1px solid #eee;text-align:right}\n"
       "th{background:#f4f4f4;position:sticky;top:0}td.l,th.l{text-align:left}tr.worst td{font-weight:bold}\n"
       "tr.ref td{background:#eef4fb}.scroll{max-height:560px;overflow:auto;border:1px solid #ddd}\n"
       ".note{color:#555;font-size:13px}\n</style></head><body>\n";
  h << "<h1>isoquad report: " << esc(d.family) << "</h1>\n<div class=\"sub\">" << n << " instances of " << esc(d.folder);
  if (!d.build.is_null())
    h << " from " << esc(d.build.value("source", "")) << "; layout on " << esc(d.build.value("reference", ""))
      << " (design centre), instances get it by " << esc(d.build.value("transfer", ""));
  h << "; " << d.layout.nodes.size() << " nodes, " << d.layout.arcs.size() << " arcs, " << d.layout.patches.size() << " patches";
  if (d.rom) h << "; ROM " << esc(d.rom_path);
  h << "</div>\n<div class=\"tiles\">\n";
  for (const auto& t : tiles)
    h << "<div class=\"tile" << (t.state > 0 ? " ok" : t.state < 0 ? " bad" : "") << "\">" << t.label << "<b>" << t.value
      << "</b><small>" << t.note << "</small></div>\n";
  h << "</div>\n";
  if (!d.failed.empty()) {
    h << "<h2>Failed instances</h2><ul>\n";
    for (const auto& f : d.failed) h << "<li>" << esc(f) << "</li>\n";
    h << "</ul>\n";
  }

  h << "<h2>Layout on the reference</h2>\n"
    << [&] {
         std::string l = "<div class=\"legend\">quad edges along an arc (the same on every instance):";
         for (int c : counts) l += key(countColour(c), std::to_string(c));
         return l + "</div>\n";
       }()
    << figure("layout.png", pic("layout.png"),
              "The family's quad layout on the reference (" + esc(ref.obj) +
                  "): each arc coloured by its subdivision count; black dots are nodes, white-centred dots irregular nodes "
                  "(interior valence &ne; 4, boundary valence &ne; 3).");

  h << "<h2>Quad meshes</h2>\n"
    << legend(ColourMap::Quality, "0", "1", "scaled Jacobian of each quad (1: a square corner everywhere; 0.3: a 17&deg; corner)")
    << figure("reference.png", pic("reference.png"),
              "Reference " + esc(ref.obj) + ": scaled Jacobian min " + fmt(ref.quality.sj_min, "%.3f") + ", mean " + fmt(ref.quality.sj_mean, "%.3f") + ".")
    << figure("worst.png", pic("worst.png"),
              "Worst instance " + std::to_string(d.worst + 1) + " (" + esc(worst.obj) + ", the lowest minimum scaled Jacobian): min " +
                  fmt(worst.quality.sj_min, "%.3f") + ", mean " + fmt(worst.quality.sj_mean, "%.3f") + ". Same camera as the reference.");
  if (!d.worst_sj.empty())
    h << figure("worst_close_up.png", pic("worst_close_up.png"),
                "Its worst quad (outlined; scaled Jacobian " + fmt(d.worst_sj[worst_quad], "%.3f") +
                    ") seen straight on, with the quads within ten typical edge lengths of it.");

  h << "<h2>Element quality</h2>\n"
    << figure("scaled_jacobian.png", pic("scaled_jacobian.png"),
              "Scaled Jacobian of every quad of the family (bars, % of all quads, log scale; x from 0 to 1; " + key(kRed, "under the target ") +
                  fmt(targets.sj_min) + ") and of the worst instance (" + key(kDark, "dots") + ").")
    << figure("angle_deviation.png", pic("angle_deviation.png"),
              "Deviation of every quad corner from 90&deg; (% of all corners, log scale; x in degrees).")
    << figure("instances_quality.png", pic("instances_quality.png"),
              "Per instance (x: row of the table below): minimum scaled Jacobian (bars, " + key(kRed, "under the target") + ") and mean (" + key(kDark, "dots") +
                  "); the dashed line is the target minimum " + fmt(targets.sj_min) + ".");
  if (have_distance)
    h << figure("instances_distance.png", pic("instances_distance.png"),
                "Per instance: two-sided distance between the quads and the input, max (bars) and mean (" + key(kDark, "dots") +
                    "), in % of the input's bounding-box diagonal; dashed: the target max " + fmt(100 * targets.distance_max) + " %.");

  h << "<h2>Instances</h2>\n<div class=\"scroll\"><table>\n<tr><th>#</th><th class=\"l\">quads</th><th class=\"l\">input</th>";
  for (const auto& p : d.parameter_names) h << "<th>" << esc(p) << "</th>";
  h << "<th>SJ min</th><th>SJ mean</th><th>inverted</th><th>angle dev max&deg;</th><th>mean&deg;</th><th>irregular</th>"
       "<th>dist max %</th><th>mean %</th>";
  if (have_loo) h << "<th>LOO rms" << unit << "</th><th>LOO max" << unit << "</th>";
  h << "<th>time s</th></tr>\n";
  for (size_t i = 0; i < n; ++i) {
    const InstanceRow& r = d.rows[i];
    h << "<tr" << (i == d.worst ? " class=\"worst\"" : i == d.reference ? " class=\"ref\"" : "") << "><td>" << i + 1
      << "</td><td class=\"l\">" << esc(r.obj) << (i == d.reference ? " (reference)" : "") << "</td><td class=\"l\">" << esc(r.source) << "</td>";
    for (double v : r.params) h << "<td>" << fmt(v, "%.6g") << "</td>";
    const Rgb c = sjColour(r.quality.sj_min);
    h << "<td style=\"background:" << cssColour(c) << (r.quality.sj_min < 0.25 ? ";color:#fff" : "") << "\">" << fmt(r.quality.sj_min, "%.3f")
      << "</td><td>" << fmt(r.quality.sj_mean, "%.4f") << "</td><td>" << r.quality.inverted << "</td><td>"
      << fmt(r.quality.angle_dev_max, "%.1f") << "</td><td>" << fmt(r.quality.angle_dev_mean, "%.2f") << "</td><td>" << r.irregular
      << "</td><td" << (r.distance_max > targets.distance_max ? " style=\"background:#f6c6c2\"" : "") << ">"
      << fmt(100 * r.distance_max, "%.4f") << "</td><td>" << fmt(100 * r.distance_mean, "%.4f") << "</td>";
    if (have_loo) h << "<td>" << fmt(r.loo_rms, "%.3g") << "</td><td>" << fmt(r.loo_max, "%.3g") << "</td>";
    h << "<td>" << fmt(r.seconds, "%.2f") << "</td></tr>\n";
  }
  h << "</table></div>\n<p class=\"note\">Element quality is measured again from the quad files; distances and times are "
       "the build's (build_report.json). The worst instance (bold) has the lowest minimum scaled Jacobian; the reference "
       "row is shaded.</p>\n";

  h << "<h2>Reduced order model</h2>\n";
  if (!d.rom) {
    h << "<p class=\"note\">No ROM given (isoquad report --rom FILE).</p>\n";
  } else {
    const rom::Rom& m = *d.rom;
    const auto& e = m.errors;
    h << "<p>" << m.modeCount() << " modes of " << m.singular_values.size() << " snapshots; " << m.vertexCount()
      << " vertices; captured energy " << fmt(100 * e.captured_energy, "%.8g") << " %; truncation RMS "
      << fmt(e.truncation_rms, "%.3g") << unit << "; leave-one-out vertex error RMS " << fmt(e.loo_rms_length, "%.4g") << unit
      << " (" << fmt(100 * e.loo_rms_length / diag, "%.3g") << " % of the " << fmt(diag, "%.4g") << unit << " diagonal), max "
      << fmt(e.loo_max_length, "%.4g") << unit << " (" << fmt(100 * e.loo_max_length / diag, "%.3g") << " %).</p>\n"
      << figure("singular_values.png", pic("singular_values.png"),
                "Singular values of the centred snapshots (log scale; x: mode), " + key(kBlue, "kept") + key(kGreyBar, "dropped") + ".")
      << figure("energy.png", pic("energy.png"),
                "Energy the first k modes leave out, 1 &minus; &Sigma;<sub>j&le;k</sub>&sigma;<sub>j</sub>&sup2; / &Sigma;&sigma;&sup2; (log scale; x: k).")
      << figure("loo_modes.png", pic("loo_modes.png"),
                "Per mode, as RMS vertex displacement in length units" + unit + " (log scale): the mode's spread over the snapshots (" +
                    key(kGreyBar, "bars") + ") and its leave-one-out prediction error (" + key(kOrange, "dots") +
                    "). A mode whose dot nears its bar is not predicted from the parameters.");
    if (have_loo)
      h << figure("loo_instances.png", pic("loo_instances.png"),
                  "Per instance: the vertex error when the ROM is rebuilt without it, RMS (bars) and max (" + key(kDark, "dots") + ")" + unit + ".");
    else
      h << "<p class=\"note\">Per-instance leave-one-out errors are known only to the build (isoquad build --report); the ROM file "
           "keeps their RMS and max.</p>\n";
    if (d.validation) {
      const auto& v = *d.validation;
      h << "<h3>Validation on " << v.rms.size() << " held-out instances (" << esc(d.validation_path) << ")</h3>\n<p>RMS "
        << fmt(v.rms_all, "%.4g") << unit << " (" << fmt(100 * v.rms_all / diag, "%.3g") << " %), max " << fmt(v.max_all, "%.4g")
        << unit << " (" << fmt(100 * v.max_all / diag, "%.3g") << " %)"
        << (v.extrapolated ? "; " + std::to_string(v.extrapolated) + " outside the training ranges" : std::string()) << ".</p>\n";
      if (!v.rms.empty())
        h << figure("validation.png", pic("validation.png"),
                    "Per held-out instance (x: row of the table): vertex error RMS (bars) and max (" + key(kDark, "dots") + ")" + unit + ".");
      h << "<table><tr><th>#</th><th class=\"l\">mesh</th><th>RMS" << unit << "</th><th>max" << unit << "</th></tr>\n";
      for (size_t i = 0; i < v.rms.size(); ++i)
        h << "<tr><td>" << i + 1 << "</td><td class=\"l\">" << esc(v.meshes[i]) << "</td><td>" << fmt(v.rms[i], "%.4g") << "</td><td>"
          << fmt(v.max[i], "%.4g") << "</td></tr>\n";
      h << "</table>\n";
    } else {
      h << "<p class=\"note\">No validation table given (--validate CSV of held-out quad meshes).</p>\n";
    }
  }

  h << "<h2>Timings and memory</h2>\n<table><tr><th class=\"l\">stage</th><th>seconds</th></tr>\n";
  if (!d.build.is_null())
    for (const auto& s : d.build.value("stages", nlohmann::json::array()))
      h << "<tr><td class=\"l\">" << esc(s.value("stage", "")) << "</td><td>" << fmt(s.value("seconds", NAN), "%.2f") << "</td></tr>\n";
  for (const auto& s : extras.stages)
    h << "<tr><td class=\"l\">" << esc(s.stage) << "</td><td>" << fmt(s.seconds, "%.2f") << "</td></tr>\n";
  if (!std::isnan(total)) h << "<tr><td class=\"l\"><b>total</b></td><td><b>" << fmt(total, "%.2f") << "</b></td></tr>\n";
  h << "</table>\n<p>Peak memory (resident) " << (peak > 0 ? bytesText(peak) : "&ndash;");
  if (!d.build.is_null()) h << " with " << d.build.value("threads", 0) << " meshing threads";
  h << ".</p>\n";
  if (have_seconds)
    h << figure("instances_time.png", pic("instances_time.png"), "Meshing time per instance (seconds; without reading the input file).");
  if (d.build.is_null())
    h << "<p class=\"note\">This folder has no build_report.json (written by isoquad build): distances and times are unknown.</p>\n";
  h << "<p class=\"note\">Pictures drawn by isoquad's own rasteriser (orthographic 3/4 view framed on the part)";
  if (!extras.command.empty()) h << "; made by <code>" << esc(extras.command) << "</code>";
  h << ".</p>\n</body></html>\n";
  const std::string page = h.str();
  writeFileAtomically((fs::path(out_dir) / "report.html").string(), page.data(), page.size());
  return pics.written;
}

}  // namespace isoquad::report
