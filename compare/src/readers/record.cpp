/// \file record.cpp
#include "impact/compare/record.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "impact/h5/h5.hpp"
#include "impact/h5/run_file.hpp"
#include "impact/scene/format.hpp"

namespace impact::compare {

Record read_sph(const std::filesystem::path& file) {
  Record r;
  r.solver = "sph";
  r.source = file.string();
  try {
    namespace rf = h5::run_file;
    namespace a = rf::attr;
    namespace se = rf::series;
    const h5::File f = h5::File::open_read(file);
    const hid_t root = f.id();
    if (!h5::has_attr(root, a::complete) || h5::read_attr_int(root, a::complete) != 1) {
      const std::string st = h5::has_attr(root, a::status) ? h5::read_attr_string(root, a::status) : "?";
      throw ReadError(file.string() + ": run is not complete (status: " + st + ")");
    }
    r.ct_s = h5::read_attr_double(root, a::ct_s);
    r.steps = h5::read_attr_int(root, a::steps);
    r.settings = "weakly-compressible SPH, d0 = " + number(h5::read_attr_double(root, a::d0)) +
                 " m, boundary " + h5::read_attr_string(root, a::boundary) + ", front " +
                 h5::read_attr_string(root, a::front);
    if (h5::has_attr(root, a::kernel) && h5::read_attr_string(root, a::kernel) != "cubic_spline")
      r.settings += ", kernel " + h5::read_attr_string(root, a::kernel);
    r.heights = h5::read(root, rf::in(rf::probes::group, rf::probes::heights));
    auto series = [&](const char* name) { return h5::read(root, rf::in(se::group, name)); };
    r.t = series(se::t);
    r.p_max = series(se::p_max);
    r.p_max_x = series(se::p_max_x);
    r.p_max_y = series(se::p_max_y);
    r.wall_force = series(se::wall_force);
    if (f.exists(rf::in(se::group, se::ct))) r.ct = series(se::ct);
    r.e_kinetic = series(se::e_kinetic);
    r.e_potential = series(se::e_potential);
    r.e_elastic = series(se::e_elastic);
    r.runup = series(se::runup);
    r.area_at_floor = series(se::area_at_floor);
    r.pair_min = series(se::pair_min);
    // (run files of earlier versions lack these)
    auto optional_series = [&](const char* name) {
      return f.exists(rf::in(se::group, name)) ? series(name) : std::vector<double>{};
    };
    r.e_inflow = optional_series(se::e_inflow);
    r.e_removed = optional_series(se::e_removed);
    r.mach = optional_series(se::mach);
    r.drho_max = optional_series(se::drho_max);
    r.runup_thick = optional_series(se::runup_thick);
    if (h5::has_attr(root, a::warnings)) {
      const std::string w = h5::read_attr_string(root, a::warnings);
      for (std::size_t b = 0, e; b < w.size(); b = e + 1) {
        e = w.find('\n', b);
        if (e == std::string::npos) e = w.size();
        if (e > b) r.warnings.push_back(w.substr(b, e - b));
      }
    }
    std::vector<hsize_t> dims;
    const std::vector<double> pp = h5::read(root, rf::in(se::group, se::probe_p), &dims);
    const std::size_t nt = r.t.size(), np = r.heights.size();
    if (pp.size() != nt * np) throw ReadError(file.string() + ": series/probe_p has the wrong shape");
    r.probe.assign(np, std::vector<double>(nt));
    for (std::size_t i = 0; i < nt; ++i)
      for (std::size_t k = 0; k < np; ++k) r.probe[k][i] = pp[i * np + k];
    if (f.exists(rf::in(rf::probes::group, rf::probes::gauges))) {
      r.gauge_x = h5::read(root, rf::in(rf::probes::group, rf::probes::gauges));
      const std::vector<double> gd = h5::read(root, rf::in(se::group, se::gauge_depth));
      const std::size_t ng = r.gauge_x.size();
      if (gd.size() != nt * ng) throw ReadError(file.string() + ": series/gauge_depth has the wrong shape");
      r.gauge_depth.assign(ng, std::vector<double>(nt));
      for (std::size_t i = 0; i < nt; ++i)
        for (std::size_t k = 0; k < ng; ++k) r.gauge_depth[k][i] = gd[i * ng + k];
    }
    namespace sn = rf::snapshot;
    if (f.exists(sn::group)) {
      for (std::size_t k = 0;; ++k) {
        const std::string g = sn::path(k);
        if (!f.exists(g)) break;
        h5::Handle grp = f.group(g);
        Snapshot s;
        s.t = h5::read_attr_double(grp.id(), sn::t);
        s.x = h5::read(grp.id(), sn::fields[0]);
        s.y = h5::read(grp.id(), sn::fields[1]);
        s.u = h5::read(grp.id(), sn::fields[2]);
        s.v = h5::read(grp.id(), sn::fields[3]);
        s.p = h5::read(grp.id(), sn::fields[4]);
        const std::vector<double> ty = h5::read(grp.id(), sn::type);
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

double first_crossing(const std::vector<double>& t, const std::vector<double>& f, double level) {
  for (std::size_t i = 1; i < t.size(); ++i)
    if (f[i - 1] < level && f[i] >= level)
      return t[i - 1] + (t[i] - t[i - 1]) * (level - f[i - 1]) / (f[i] - f[i - 1]);
  return std::numeric_limits<double>::quiet_NaN();
}

double time_mean(const std::vector<double>& t, const std::vector<double>& f, double t0, double t1) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (t.size() < 2 || !(t1 > t0) || t.front() > t0 || t.back() < t1) return nan;
  double sum = 0.;
  for (std::size_t i = 1; i < t.size(); ++i) {
    const double a = std::max(t[i - 1], t0), b = std::min(t[i], t1);
    if (!(b > a)) continue;  // outside the window, or a vertical step of a digitised curve
    if (!std::isfinite(f[i - 1]) || !std::isfinite(f[i])) return nan;
    const double slope = (f[i] - f[i - 1]) / (t[i] - t[i - 1]);
    const double fa = f[i - 1] + slope * (a - t[i - 1]), fb = f[i - 1] + slope * (b - t[i - 1]);
    sum += 0.5 * (fa + fb) * (b - a);
  }
  return sum / (t1 - t0);
}

/// Mean of f over the samples with t0 <= t <= t1 (NaN when the run does not
/// reach t1, its last sample more than one sample interval short of it).
double window_mean(const std::vector<double>& t, const std::vector<double>& f, double t0, double t1) {
  const double every = t.size() > 1 ? t[1] - t[0] : 0.;
  if (t.empty() || t.back() < t1 - every * (1. + 1e-9) - 1e-12 * t1) return std::numeric_limits<double>::quiet_NaN();
  double sum = 0.;
  int n = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= t0 && t[i] <= t1 * (1. + 1e-9) && std::isfinite(f[i])) {
      sum += f[i];
      ++n;
    }
  return n ? sum / n : std::numeric_limits<double>::quiet_NaN();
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
