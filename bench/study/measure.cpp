/// \file measure.cpp
/// \brief Each run's figures against the references, and the study's tables (trade, convergence, cost, stability).
#include "study.hpp"

namespace impact::study {

// ------------------------------------------------------------------ metrics

std::vector<Metric> measure(const Run& r) {
  using namespace impact;
  scene::Scene s = scene::load(r.scene, r.sets);
  std::optional<compare::Record> rs, rf;
  if (r.solver == "sph") rs = compare::read_sph(r.dir / "run.h5");
  else rf = compare::read_foam(r.dir / "case");
  const compare::Inputs in = compare::make_inputs(std::move(s), r.scene.string(), std::move(rs), std::move(rf));
  const compare::Tables t = compare::make_tables(in);
  const compare::Record& rec = in.sph ? *in.sph : *in.foam;
  std::vector<Metric> m;
  if (in.scene.physics.compressible) {
    const auto st = compare::very_short_times(in.scene);
    for (const auto& row : t.very_short)
      if (row.solver == r.solver && !st.empty() && row.st == st.front()) {
        m.push_back({"peak", row.peak_pa, row.pj_pa, row.rel_err, "p_J = rho0 c0 v0"});
        break;
      }
    for (const auto& w : t.wall_agreement)
      if (w.pair == r.solver + "-acoustic" && (w.window == "plateau" || w.window == "relief"))
        m.push_back({"bed_" + w.window, w.rms_rel, 0., w.rms_rel, "acoustic series (RMS over p_J)"});
    if (r.term == "short") {
      for (const auto& i : t.impulse)
        if (std::abs(i.window_s - 0.01) < 1e-12 && i.y == in.scene.probes.heights.front()) {
          const auto v = r.solver == "sph" ? i.sph : i.foam;
          if (v) m.push_back({"impulse_bed", *v, i.cooker_peregrine, *v / i.cooker_peregrine - 1., "P(y) at the bed"});
        } else if (std::isnan(i.y)) {  // the whole wall: force impulse against the depth integral of P
          const auto v = r.solver == "sph" ? i.sph : i.foam;
          if (v) m.push_back({"impulse_wall", *v, i.cooker_peregrine, *v / i.cooker_peregrine - 1., "integral of P(y) over h0"});
        }
      // Run-up at the end: no analytic reference; against the group's reference run (later)
      for (std::size_t k = rec.runup.size(); k-- > 0;)
        if (std::isfinite(rec.runup[k])) {
          m.push_back({"runup", rec.runup[k], 0., 0., ""});
          break;
        }
    }
  } else {
    for (const auto& row : t.long_term) {
      if (row.solver != r.solver) continue;
      // The jet's largest run-up: no analytic reference (a thin sheet leaves the
      // wall's top corner at a speed the resolution sets); against the group's reference run
      if (row.regime == "jet") {
        if (row.runup_m) m.push_back({"jet_runup", *row.runup_m, 0., 0., ""});
        continue;  // the jump relation describes the jet's flow only once it has settled
      }
      if (row.regime != "reflected bore") continue;  // a tank's water column: no theory here
      if (row.h1_m) m.push_back({"bore_h1", *row.h1_m, row.h1_theory_m, *row.h1_m / row.h1_theory_m - 1., "jump relation h1"});
      if (row.bore_speed_mps)
        m.push_back({"bore_speed", *row.bore_speed_mps, row.bore_speed_theory_mps,
                     *row.bore_speed_mps / row.bore_speed_theory_mps - 1., "jump relation w"});
      if (row.wall_force_npm)
        m.push_back({"wall_force", *row.wall_force_npm, row.ref_force_npm, *row.wall_force_npm / row.ref_force_npm - 1.,
                     "rho0 g h1^2 / 2"});
    }
  }
  return m;
}

// ------------------------------------------------------------------ tables


/// Fills the metrics with no analytic reference (run-up) from each group's
/// reference run: the finest of a resolution series, the first run otherwise.
void relative_metrics(const Plan& p, std::vector<Measured>& M) {
  for (const auto& G : p.groups) {
    std::optional<std::size_t> ref;
    for (std::size_t k : G.runs) {
      if (M[k].outcome.state != "ok") continue;
      if (!ref) ref = k;
      else if (G.convergence && p.runs[k].resolution < p.runs[*ref].resolution) ref = k;
    }
    for (std::size_t k : G.runs)
      for (auto& m : M[k].metrics) {
        if (!m.against.empty()) continue;
        if (ref && k == *ref) {  // the reference itself: no error, and not a point of the trade
          m.reference = m.value;
          m.error = NAN;
          m.against = "none (the group's reference run for this metric)";
          continue;
        }
        const Metric* r = nullptr;
        if (ref)
          for (const auto& x : M[*ref].metrics)
            if (x.name == m.name) r = &x;
        if (!r || r->value == 0.) {
          m.against = "none";
          m.error = NAN;
          continue;
        }
        m.reference = r->value;
        m.error = m.value / r->value - 1.;
        m.against = "run " + p.runs[*ref].label + " (no analytic reference)";
      }
  }
}

std::string status_of(const Measured& m) {
  const auto& o = m.outcome;
  if (!m.measure_error.empty()) return "unreadable: " + m.measure_error;
  if (o.state == "ok") return "ok";
  return o.detail.empty() ? o.state : o.state + ": " + o.detail;
}

std::string value_text(const Run& r) { return r.value ? number(*r.value, 6) : r.label; }

std::string trade_csv(const Plan& p, const std::vector<Measured>& M) {
  std::ostringstream o;
  o << "solver,scene,knob,value,ct_s,metric,error,status\n";
  for (std::size_t k = 0; k < p.runs.size(); ++k) {
    const Run& r = p.runs[k];
    if (r.kind != "trade") continue;
    const std::string head = r.solver + "," + csv_quote(r.scene.stem().string() + " (" + r.term + ")") + "," +
                             csv_quote(r.knob) + "," + csv_quote(value_text(r)) + ",";
    const std::string ct = M[k].outcome.state == "ok" || M[k].outcome.state == "failed" ? number(M[k].outcome.ct_s, 4) : "";
    if (M[k].metrics.empty()) {
      o << head << ct << ",,," << csv_quote(status_of(M[k])) << "\n";
      continue;
    }
    for (const auto& m : M[k].metrics)
      o << head << ct << "," << m.name << "," << (std::isfinite(m.error) ? number(m.error, 5) : "") << ","
        << csv_quote("ok; against " + m.against) << "\n";
  }
  return o.str();
}

std::vector<Point> points(const Plan& p, const std::vector<Measured>& M, const std::string& solver,
                          const std::string& metric) {
  std::vector<Point> v;
  for (std::size_t k = 0; k < p.runs.size(); ++k) {
    if (p.runs[k].kind != "trade" || p.runs[k].solver != solver || M[k].outcome.state != "ok") continue;
    for (const auto& m : M[k].metrics)
      if (m.name == metric && std::isfinite(m.error)) v.push_back({M[k].outcome.ct_s, std::abs(m.error), k});
  }
  std::sort(v.begin(), v.end(), [](const Point& a, const Point& b) { return a.ct < b.ct; });
  return v;
}

/// The non-dominated points (no other is both cheaper and more accurate), by CT.
std::vector<Point> front(const std::vector<Point>& v) {
  std::vector<Point> f;
  double best = INFINITY;
  for (const auto& x : v)
    if (x.err < best) {
      f.push_back(x);
      best = x.err;
    }
  return f;
}

struct Fit {
  double order = NAN, r2 = NAN, richardson = NAN;
  int n = 0;
};

Fit fit_order(const std::vector<std::pair<double, double>>& he,  // (h, |error|), h ascending
              const std::vector<std::pair<double, double>>& hv) {  // (h, value)
  Fit f;
  f.n = static_cast<int>(he.size());
  if (he.size() >= 3) {
    double sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
    const double n = static_cast<double>(he.size());
    for (const auto& [h, e] : he) {
      const double x = std::log(h), y = std::log(std::max(e, 1e-12));
      sx += x, sy += y, sxx += x * x, sxy += x * y, syy += y * y;
    }
    const double cov = sxy - sx * sy / n, vx = sxx - sx * sx / n, vy = syy - sy * sy / n;
    f.order = cov / vx;
    f.r2 = vy > 0. ? cov * cov / (vx * vy) : 1.;
  }
  if (hv.size() >= 3) {  // from the three finest: (f3 - f2) / (f2 - f1) = r^p
    const auto& [h1, f1] = hv[0];
    const auto& [h2, f2] = hv[1];
    const auto& [h3, f3] = hv[2];
    const double r = h2 / h1;
    if (std::abs(h3 / h2 - r) < 1e-6 * r && f2 != f1) f.richardson = std::log(std::abs((f3 - f2) / (f2 - f1))) / std::log(r);
  }
  return f;
}

std::string convergence_csv(const Plan& p, const std::vector<Measured>& M, std::ostringstream& md) {
  std::ostringstream o;
  o << "solver,metric,order,r2,group,knob,resolutions,richardson_order\n";
  md << "| solver | group | metric | order | r2 | Richardson order (three finest) | resolutions |\n|---|---|---|---|---|---|---|\n";
  for (const auto& G : p.groups) {
    if (!G.convergence) continue;
    for (const auto& name : kMetrics) {
      std::vector<std::pair<double, double>> he, hv;
      std::string res;
      for (std::size_t k : G.runs) {
        if (M[k].outcome.state != "ok") continue;
        for (const auto& m : M[k].metrics)
          if (m.name == name) {
            if (std::isfinite(m.error) && m.against.find("no analytic") == std::string::npos)
              he.push_back({p.runs[k].resolution, std::abs(m.error)});
            hv.push_back({p.runs[k].resolution, m.value});
            if (!res.empty()) res += ' ';
            res += number(p.runs[k].resolution, 4);
          }
      }
      if (hv.size() < 3) continue;
      std::sort(he.begin(), he.end());
      std::sort(hv.begin(), hv.end());
      const Fit f = fit_order(he, hv);
      auto n = [](double x) { return std::isfinite(x) ? number(x, 3) : std::string{}; };
      o << G.solver << "," << name << "," << n(f.order) << "," << n(f.r2) << "," << G.name << "," << G.knob << ","
        << csv_quote(res) << "," << n(f.richardson) << "\n";
      md << "| " << G.solver << " | " << G.name << " | " << name << " | " << (n(f.order).empty() ? "-" : n(f.order))
         << " | " << (n(f.r2).empty() ? "-" : n(f.r2)) << " | " << (n(f.richardson).empty() ? "-" : n(f.richardson))
         << " | " << res << " |\n";
    }
  }
  return o.str();
}

std::string cost_csv(const Plan& p, const std::vector<Measured>& M, std::ostringstream& md) {
  std::ostringstream o;
  o << "solver,switched,ct_s,ct_saved_s,ct_saved_pct,metric,error,baseline_error,status\n";
  md << "| solver | switched | CT [s] | CT saved | metric changes (error, baseline's in brackets) | status |\n"
        "|---|---|---|---|---|---|\n";
  for (const auto& G : p.groups) {
    if (G.kind != "cost" || G.runs.empty()) continue;
    const std::size_t b = G.runs.front();
    for (std::size_t k : G.runs) {
      const Run& r = p.runs[k];
      const bool ok = M[k].outcome.state == "ok", base_ok = M[b].outcome.state == "ok";
      const double ct = M[k].outcome.ct_s, ctb = M[b].outcome.ct_s;
      const bool both = ok && base_ok;
      const double pct = 100. * (ctb - ct) / ctb;
      const std::string saved = both ? number(ctb - ct, 4) : "", pct_text = both ? number(pct, 3) : "";
      std::string changes;
      if (M[k].metrics.empty())
        o << r.solver << "," << csv_quote(r.label) << "," << (ok ? number(ct, 4) : "") << "," << saved << ","
          << pct_text << ",,,," << csv_quote(status_of(M[k])) << "\n";
      for (const auto& m : M[k].metrics) {
        std::optional<double> be;  // the baseline's error of the same metric
        for (const auto& x : M[b].metrics)
          if (x.name == m.name && std::isfinite(x.error)) be = x.error;
        o << r.solver << "," << csv_quote(r.label) << "," << number(ct, 4) << "," << saved << "," << pct_text << ","
          << m.name << "," << (std::isfinite(m.error) ? number(m.error, 4) : "") << "," << (be ? number(*be, 4) : "")
          << ",ok\n";
        changes += m.name + " " + (std::isfinite(m.error) ? str("{:+.2f} %", 100. * m.error) : "-") +
                   (be ? " (" + str("{:+.2f} %", 100. * *be) + ")" : "") + "; ";
      }
      md << "| " << r.solver << " | " << r.label << " | " << (ok ? str("{:.1f}", ct) : "-") << " | "
         << (both ? str("{:.0f} %", pct) : "-") << " | " << changes << " | " << status_of(M[k])
         << " |\n";
    }
  }
  return o.str();
}

std::string outcome_word(const Measured& m) {
  const auto& s = m.outcome.state;
  return s == "ok" ? "stable" : s;
}

std::string stability_csv(const Plan& p, const std::vector<Measured>& M) {
  std::ostringstream o;
  o << "solver,knob,value,outcome,detail\n";
  for (std::size_t k = 0; k < p.runs.size(); ++k) {
    const Run& r = p.runs[k];
    if (r.kind != "stability") continue;
    std::string detail = M[k].outcome.detail;
    if (M[k].outcome.state == "ok") {  // "CT    3.12 s (...)" as one spaced line
      std::string t;
      for (char c : detail)
        if (c != ' ' || (!t.empty() && t.back() != ' ')) t += c;
      detail = t;
    }
    if (M[k].outcome.state == "ok") detail = "ran to ST " + impact::number(r.end_time, 4) +
                                             " s; " + detail;
    o << r.solver << "," << csv_quote(r.group + ": " + r.knob) << "," << csv_quote(value_text(r)) << ","
      << outcome_word(M[k]) << "," << csv_quote(detail) << "\n";
  }
  return o.str();
}


}  // namespace impact::study
