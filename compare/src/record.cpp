/// \file record.cpp
#include "impact/compare/record.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

#include "impact/h5/h5.hpp"

namespace impact::compare {

Record read_sph(const std::filesystem::path& file) {
  Record r;
  r.solver = "sph";
  r.source = file.string();
  try {
    const h5::File f = h5::File::open_read(file);
    const hid_t root = f.id();
    if (!h5::has_attr(root, "complete") || h5::read_attr_int(root, "complete") != 1) {
      const std::string st = h5::has_attr(root, "status") ? h5::read_attr_string(root, "status") : "?";
      throw ReadError(file.string() + ": run is not complete (status: " + st + ")");
    }
    r.ct_s = h5::read_attr_double(root, "ct_s");
    r.steps = h5::read_attr_int(root, "steps");
    char d0[32];
    std::snprintf(d0, sizeof d0, "%g", h5::read_attr_double(root, "d0"));
    r.settings = std::string("weakly-compressible SPH, d0 = ") + d0 + " m, boundary " +
                 h5::read_attr_string(root, "boundary") + ", front " + h5::read_attr_string(root, "front");
    r.heights = h5::read(root, "probes/heights");
    r.t = h5::read(root, "series/t");
    r.p_max = h5::read(root, "series/p_max");
    r.p_max_x = h5::read(root, "series/p_max_x");
    r.p_max_y = h5::read(root, "series/p_max_y");
    r.wall_force = h5::read(root, "series/wall_force");
    if (f.exists("series/ct")) r.ct = h5::read(root, "series/ct");
    r.e_kinetic = h5::read(root, "series/e_kinetic");
    r.e_potential = h5::read(root, "series/e_potential");
    r.e_elastic = h5::read(root, "series/e_elastic");
    std::vector<hsize_t> dims;
    const std::vector<double> pp = h5::read(root, "series/probe_p", &dims);
    const std::size_t nt = r.t.size(), np = r.heights.size();
    if (pp.size() != nt * np) throw ReadError(file.string() + ": series/probe_p has the wrong shape");
    r.probe.assign(np, std::vector<double>(nt));
    for (std::size_t i = 0; i < nt; ++i)
      for (std::size_t k = 0; k < np; ++k) r.probe[k][i] = pp[i * np + k];
    if (f.exists("snapshots")) {
      for (int k = 0;; ++k) {
        char g[32];
        std::snprintf(g, sizeof g, "snapshots/%04d", k);
        if (!f.exists(g)) break;
        h5::Handle grp = f.group(g);
        Snapshot s;
        s.t = h5::read_attr_double(grp.id(), "t");
        s.x = h5::read(grp.id(), "x");
        s.y = h5::read(grp.id(), "y");
        s.p = h5::read(grp.id(), "p");
        s.u = h5::read(grp.id(), "u");
        s.v = h5::read(grp.id(), "v");
        const std::vector<double> ty = h5::read(grp.id(), "type");
        s.type.assign(ty.begin(), ty.end());
        r.snapshots.push_back(std::move(s));
      }
    }
  } catch (const h5::Error& e) {
    throw ReadError(file.string() + ": " + e.what());
  }
  return r;
}

double at(const std::vector<double>& t, const std::vector<double>& f, double ts) {
  if (t.empty() || ts < t.front() || ts > t.back()) return std::numeric_limits<double>::quiet_NaN();
  std::size_t i = 0;
  while (i + 1 < t.size() && t[i + 1] < ts) ++i;
  if (i + 1 == t.size()) return f[i];
  const double w = (ts - t[i]) / (t[i + 1] - t[i]);
  return (1. - w) * f[i] + w * f[i + 1];
}

WindowError window_error(const std::vector<double>& t, const std::vector<double>& f,
                         const std::function<double(double)>& ref, double t0, double t1,
                         double scale) {
  WindowError e;
  double s2 = 0.;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < t0 || t[i] > t1 || !std::isfinite(f[i])) continue;
    const double r = ref(t[i]);
    if (!std::isfinite(r)) continue;  // the reference does not cover this time
    const double d = f[i] - r;
    s2 += d * d;
    e.peak_rel = std::max(e.peak_rel, std::abs(d) / scale);
    ++e.samples;
  }
  e.rms_rel = e.samples ? std::sqrt(s2 / e.samples) / scale : std::numeric_limits<double>::quiet_NaN();
  return e;
}

}  // namespace impact::compare
