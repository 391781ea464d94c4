/// \file run.cpp
#include "impact/sph/run.hpp"

#include <fmt/format.h>
#include <omp.h>
#include <sched.h>


#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <thread>
#include <vector>

#include "impact/h5/h5.hpp"
#include "impact/h5/run_file.hpp"
#include "impact/scene/resources.hpp"
#include "impact/sph/geometry.hpp"
#include "impact/sph/observables.hpp"
#include "impact/sph/version.hpp"

namespace impact::sph {

double probe_x(const scene::Scene& s) { return s.geometry.L - s.probes.x_offset; }

namespace {

using Clock = std::chrono::steady_clock;

/// |rho / rho0 - 1| above which a run with an artificial sound speed warns.
constexpr double kDensityWarning = 0.01;

/// Wall force per unit width: the integral of the Shepard-interpolated fluid
/// pressure along the wall face x = L, sampled every d0 / 2 up to where the
/// kernel sum says the water ends.
double wall_force(const Solver& S, const scene::Scene& s) {
  const double dy = 0.5 * s.sph.d0;
  const double xw = s.geometry.L;
  const double top = s.geometry.height;
  double F = 0.;
  for (double y = 0.5 * dy; y < top; y += dy) {
    const ProbeReading r = probe(S.particles(), S.cells(), S.kernel(), xw, y);
    if (r.kernel_sum >= s.probes.min_kernel_sum) F += r.p * dy;
  }
  return F;
}

/// The HDF5 run file and its XDMF index.
class RunWriter {
 public:
  RunWriter(const scene::Scene& s, const Solver& S, const std::filesystem::path& dir)
      : scene_(s), dir_(dir) {
    std::filesystem::create_directories(dir);
    path_ = dir / (s.name + ".h5");
    xdmf_ = dir / (s.name + ".xmf");
    std::filesystem::remove(xdmf_);
    file_ = h5::File::create(path_);
    const hid_t root = file_.id();
    namespace a = h5::run_file::attr;
    h5::write_attr(root, a::complete, std::int64_t{0});
    h5::write_attr(root, a::status, std::string("running"));
    h5::write_attr(root, a::version, std::string(kVersion));
    h5::write_attr(root, a::solver, std::string("sph"));
    h5::write_attr(root, a::scene_name, s.name);
    h5::write_attr(root, a::scene_source, s.source);
    h5::write_attr(root, a::scene_text, s.text);
    h5::write_attr(root, a::boundary, std::string(scene::to_string(s.sph.boundary)));
    h5::write_attr(root, a::front, std::string(scene::to_string(s.sph.front)));
    h5::write_attr(root, a::kernel, std::string(scene::to_string(s.sph.kernel)));
    h5::write_attr(root, a::n_fluid, static_cast<std::int64_t>(S.particles().count_fluid()));
    h5::write_attr(root, a::n_boundary, static_cast<std::int64_t>(S.particles().count_boundary()));
    h5::write_attr(root, a::threads, static_cast<std::int64_t>(S.threads()));
    h5::write_attr(root, a::d0, s.sph.d0);
    h5::write_attr(root, a::h, s.h());
    h5::write_attr(root, a::c0, s.fluid.c0);
    h5::write_attr(root, a::rho0, s.fluid.rho0);
    h5::write_attr(root, a::v0, s.geometry.v0);
    h5::write_attr(root, a::h0, s.geometry.h0);
    h5::write_attr(root, a::L, s.geometry.L);
    h5::write_attr(root, a::p_J, s.p_J());

    namespace pr = h5::run_file::probes;
    probes_ = file_.group(pr::group);
    h5::write(probes_.id(), pr::heights, s.probes.heights);
    h5::write_attr(probes_.id(), pr::x, probe_x(s));
    h5::write_attr(probes_.id(), pr::min_kernel_sum, s.probes.min_kernel_sum);
    h5::write_attr(probes_.id(), pr::rule, std::string("sum W V p / sum W V over fluid particles"));
    if (!s.probes.gauges.empty()) h5::write(probes_.id(), pr::gauges, s.probes.gauges);
    namespace se = h5::run_file::series;
    series_ = file_.group(se::group);
    const std::size_t np = s.probes.heights.size();
    for (const char* name : se::scalars) cols_.emplace_back(series_.id(), name, 1);
    probe_p_ = h5::Series(series_.id(), se::probe_p, np);
    probe_w_ = h5::Series(series_.id(), se::probe_kernel_sum, np);
    if (!s.probes.gauges.empty()) gauge_ = h5::Series(series_.id(), se::gauge_depth, s.probes.gauges.size());
    snaps_ = file_.group(h5::run_file::snapshot::group);
    file_.flush();
  }

  /// Append one sample of every series (ct: computing time since the start
  /// of the time loop [s]); returns the field peak it recorded.
  FieldPeak sample(const Solver& S, double ct) {
    const FieldPeak f = field_peak(S.particles());
    const Energy e = energy(S.particles(), S.eos(), S.gravity());
    last_ = compressibility(S.particles(), scene_.fluid.c0, scene_.fluid.rho0);
    const double vals[] = {S.time(),   static_cast<double>(S.steps()), S.last_dt(), f.p, f.x, f.y,
                           wall_force(S, scene_), e.kinetic, e.potential, e.elastic, ct,
                           runup(S.particles(), scene_.geometry.L, scene_.sph.d0),
                           area_at_floor(S.particles(), scene_.fluid.p_vapour - scene_.fluid.p_atm),
                           S.nearest_pair(), S.inflow().energy, S.removed_energy(), last_.mach, last_.drho,
                           runup_thick(S.particles(), scene_.geometry.L, scene_.sph.d0, rows_)};
    static_assert(std::size(vals) == std::size(h5::run_file::series::scalars));
    for (std::size_t k = 0; k < cols_.size(); ++k) cols_[k].append(vals[k]);
    const double xp = probe_x(scene_);
    row_p_.clear();
    row_w_.clear();
    for (double y : scene_.probes.heights) {
      const ProbeReading r = probe(S.particles(), S.cells(), S.kernel(), xp, y);
      row_w_.push_back(r.kernel_sum);
      row_p_.push_back(r.kernel_sum >= scene_.probes.min_kernel_sum
                           ? r.p
                           : std::numeric_limits<double>::quiet_NaN());
    }
    probe_p_.append(row_p_.data());
    probe_w_.append(row_w_.data());
    if (!scene_.probes.gauges.empty()) {
      row_g_.clear();
      for (double x : scene_.probes.gauges) row_g_.push_back(depth_at(S.particles(), x, 2. * scene_.sph.d0));
      gauge_.append(row_g_.data());
    }
    file_.flush();
    return f;
  }

  /// The compressibility at the last sample.
  [[nodiscard]] const Compressibility& compressibility_now() const noexcept { return last_; }

  void snapshot(const Solver& S) {
    namespace sn = h5::run_file::snapshot;
    const Particles& P = S.particles();
    h5::Handle g = file_.group(sn::path(times_.size()));
    h5::write_attr(g.id(), sn::t, S.time());
    h5::write_attr(g.id(), sn::step, static_cast<std::int64_t>(S.steps()));
    const std::vector<Real>* fields[] = {&P.x, &P.y, &P.u, &P.v, &P.p, &P.rho};
    static_assert(std::size(fields) == std::size(sn::fields));
    for (std::size_t k = 0; k < std::size(fields); ++k) h5::write(g.id(), sn::fields[k], *fields[k]);
    std::vector<std::uint8_t> kind(P.size());
    for (std::size_t i = 0; i < P.size(); ++i) kind[i] = static_cast<std::uint8_t>(P.kind[i]);
    h5::write(g.id(), sn::type, kind);
    h5::write(g.id(), sn::id, P.id);
    times_.push_back(S.time());
    file_.flush();
    write_xdmf(P.size());
  }

  void finish(const Solver& S, double ct, const std::string& warnings) {
    namespace a = h5::run_file::attr;
    const hid_t root = file_.id();
    h5::write_attr(root, a::inflow_particles, static_cast<std::int64_t>(S.inflow().particles));
    h5::write_attr(root, a::warnings, warnings);
    h5::write_attr(root, a::steps, static_cast<std::int64_t>(S.steps()));
    h5::write_attr(root, a::ct_s, ct);
    h5::write_attr(root, a::end_time, S.time());
    h5::write_attr(root, a::pairs, static_cast<std::int64_t>(S.pair_count()));
    h5::write_attr(root, a::removed, static_cast<std::int64_t>(S.removed()));
    h5::write_attr(root, a::status, std::string("complete"));
    h5::write_attr(root, a::complete, std::int64_t{1});
    file_.flush();
  }

  void fail(const Solver& S, const std::string& why, double ct) {
    namespace a = h5::run_file::attr;
    const hid_t root = file_.id();
    h5::write_attr(root, a::steps, static_cast<std::int64_t>(S.steps()));
    h5::write_attr(root, a::ct_s, ct);
    h5::write_attr(root, a::end_time, S.time());
    h5::write_attr(root, a::removed, static_cast<std::int64_t>(S.removed()));
    h5::write_attr(root, a::status, "failed: " + why);
    file_.flush();
  }

  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  [[nodiscard]] const std::filesystem::path& xdmf() const { return xdmf_; }

 private:
  /// ParaView index of the snapshots: a temporal collection of point clouds,
  /// geometry joined from the x and y datasets. Written to a temporary file
  /// and renamed, so a reader never sees half of it.
  void write_xdmf(std::size_t n) const {
    const std::string h5name = path_.filename().string();
    std::ostringstream os;
    os << "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
       << "<Xdmf Version=\"2.0\">\n <Domain>\n"
       << "  <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    namespace sn = h5::run_file::snapshot;
    for (std::size_t k = 0; k < times_.size(); ++k) {
      std::string g = sn::path(k);
      g.insert(g.begin(), '/');
      auto item = [&](const char* ds, const char* type, int prec) {
        std::ostringstream d;
        d << "<DataItem Dimensions=\"" << n << "\" NumberType=\"" << type << "\" Precision=\""
          << prec << "\" Format=\"HDF\">" << h5name << ":" << g << "/" << ds << "</DataItem>";
        return d.str();
      };
      auto attribute = [&](const char* ds, const char* type, int prec) {
        os << "    <Attribute Name=\"" << ds << "\" AttributeType=\"Scalar\" Center=\"Node\">\n     "
           << item(ds, type, prec) << "\n    </Attribute>\n";
      };
      os << "   <Grid Name=\"t" << k << "\" GridType=\"Uniform\">\n"
         << "    <Time Value=\"" << times_[k] << "\"/>\n"
         << "    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\"/>\n"
         << "    <Geometry GeometryType=\"XY\">\n"
         << "     <DataItem ItemType=\"Function\" Function=\"JOIN($0, $1)\" Dimensions=\"" << n
         << " 2\">\n      " << item(sn::fields[0], "Float", 8) << "\n      " << item(sn::fields[1], "Float", 8)
         << "\n     </DataItem>\n    </Geometry>\n";
      for (std::size_t f = 2; f < std::size(sn::fields); ++f) attribute(sn::fields[f], "Float", 8);
      attribute(sn::type, "UChar", 1);
      os << "   </Grid>\n";
    }
    os << "  </Grid>\n </Domain>\n</Xdmf>\n";
    const auto tmp = xdmf_.string() + ".tmp";
    {
      std::ofstream out(tmp);
      out << os.str();
    }
    std::filesystem::rename(tmp, xdmf_);
  }

  const scene::Scene& scene_;
  std::filesystem::path dir_, path_, xdmf_;
  h5::File file_;
  h5::Handle probes_, series_, snaps_;
  std::vector<h5::Series> cols_;
  h5::Series probe_p_, probe_w_, gauge_;
  std::vector<double> row_p_, row_w_, row_g_;
  std::vector<std::uint8_t> rows_;  // runup_thick's scratch
  Compressibility last_;
  std::vector<double> times_;
};

std::string fmt_time(double s) {
  return s < 120. ? fmt::format("{:.1f} s", s) : fmt::format("{:.1f} min", s / 60.);
}

/// The cores this process may run on that nothing else is running on now:
/// its CPU affinity less the other runnable tasks (/proc/loadavg's first
/// count, this thread taken off; the least of five looks 20 ms apart, so a
/// task that only blinks awake does not count), at least 1. A run beside
/// another job on a 2-core machine then takes 1 thread instead of 2 that
/// wait on each other (measured: 12.7 s against 13.5-18.0 s).
int free_cores() {
  cpu_set_t set;
  CPU_ZERO(&set);
  const int cores = ::sched_getaffinity(0, sizeof set, &set) == 0 ? CPU_COUNT(&set) : omp_get_num_procs();
  int others = cores;
  for (int k = 0; k < 5; ++k) {
    std::ifstream f("/proc/loadavg");
    double l1, l5, l15;
    int running = 0;
    char slash;
    if (!(f >> l1 >> l5 >> l15 >> running >> slash)) return cores;  // no /proc: every core
    others = std::min(others, std::max(running - 1, 0));
    if (others == 0) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return std::max(1, cores - others);
}

}  // namespace

RunSummary run(const scene::Scene& s, const RunOptions& opt) {
  const double t_end = opt.end_time.value_or(s.run.end_time);
  if (!(t_end > 0.)) throw RunError("end time must be positive");
  // Particle arrays, the pair list (about 15 entries each), cell list,
  // integrator and rates: about 450 bytes per particle.
  scene::require_memory(s, "SPH particles", static_cast<double>(s.sph_particle_count()), 450.);
  SolverOptions so;
  if (opt.threads) so.threads = *opt.threads;
  else if (s.sph.threads == 0) so.threads = free_cores();
  Solver S(s, build_impact(s), so);
  // The observables' loops run on the solver's threads too: a team of the
  // runtime's default size would keep an idle thread spinning between
  // samples (with [sph] threads = 1 it took 3.5 x the run's CPU time).
  omp_set_num_threads(S.threads());
  RunWriter out(s, S, opt.out_dir);

  RunSummary sum;
  sum.file = out.path();
  sum.xdmf = out.xdmf();
  sum.n_fluid = S.particles().count_fluid();
  sum.n_boundary = S.particles().count_boundary();
  sum.peak.p = std::numeric_limits<double>::lowest();

  std::vector<double> snaps;
  for (double t : s.run.snapshot_times) {
    if (t <= t_end * (1. + 1e-12)) snaps.push_back(std::min(t, t_end));
  }
  const double dts = s.probes.interval;
  // Sample k is taken at the first step that ends at or after k * dts, at
  // that step's time (the series' t): the steps keep their CFL length, and
  // only the snapshots and the end are landed on exactly. Landing on every
  // sample cut the paper scene's 1.15e-6 s steps to 5 per 5e-6 s interval
  // where 4.4 do (13 % more steps), and a dam break's 7.3e-5 s steps to 2
  // per 1e-4 s (46 % more). Two samples are thus at most dts + dt apart.
  long k_sample = 0;  // next sample index
  std::size_t k_snap = 0;
  const auto t0 = Clock::now();
  auto last_print = t0;
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  const double tol = 1e-12 * std::max(t_end, 1e-30);

  // An artificial sound speed ([physics] compressible = false) is a model
  // of incompressible water only while the density barely varies.
  std::string warnings;
  bool warned = false;
  auto observe = [&] {
    if (S.time() + tol >= static_cast<double>(k_sample) * dts) {
      const FieldPeak f = out.sample(S, elapsed());
      if (f.p > sum.peak.p) {
        sum.peak = f;
        sum.peak_time = S.time();
      }
      const Compressibility& c = out.compressibility_now();
      if (c.mach > sum.mach) {
        sum.mach = c.mach;
        sum.mach_time = S.time();
      }
      if (c.drho > sum.drho) {
        sum.drho = c.drho;
        sum.drho_time = S.time();
      }
      if (!s.physics.compressible && c.drho > kDensityWarning && !warned) {
        warned = true;
        const std::string b = fmt::format(
            "the density varies by {:.2f} % (above {:.0f} %) at ST {:.4g} s, Mach {:.3f}: the "
            "artificial sound speed c0 = {:g} m/s is low for this flow",
            100. * c.drho, 100. * kDensityWarning, S.time(), c.mach, s.fluid.c0);
        warnings += b + "\n";
        std::fprintf(stderr, "sph %s: warning: %s\n", s.name.c_str(), b.c_str());
      }
      while (static_cast<double>(k_sample) * dts <= S.time() + tol) ++k_sample;
    }
    while (k_snap < snaps.size() && S.time() + tol >= snaps[k_snap]) {
      out.snapshot(S);
      ++k_snap;
    }
  };

  try {
    observe();
    while (S.time() < t_end - tol) {
      const double target = k_snap < snaps.size() ? std::min(t_end, snaps[k_snap]) : t_end;
      S.step(target);  // checks the state ([checks]) at every step
      observe();
      if (opt.progress && std::chrono::duration<double>(Clock::now() - last_print).count() >=
                              opt.progress_every_s) {
        last_print = Clock::now();
        const double el = elapsed();
        const double eta = el * (t_end - S.time()) / std::max(S.time(), 1e-30);
        std::fprintf(stderr, "sph %s: step %ld  ST %.4e s  dt %.3e s  CT %s  ETA %s\n",
                     s.name.c_str(), S.steps(), S.time(), S.last_dt(), fmt_time(el).c_str(),
                     fmt_time(eta).c_str());
      }
    }
  } catch (const std::exception& e) {
    out.fail(S, e.what(), elapsed());
    throw RunError(s.name + ": run failed: " + e.what() + " (run file " + out.path().string() +
                   " left marked incomplete)");
  }
  sum.steps = S.steps();
  sum.threads = S.threads();
  sum.ct_s = elapsed();
  sum.end_time = S.time();
  sum.pairs = S.pair_count();
  sum.removed = S.removed();
  sum.inflow = S.inflow();
  sum.warnings = warnings;
  out.finish(S, sum.ct_s, warnings);
  return sum;
}

}  // namespace impact::sph
