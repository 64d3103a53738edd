#include "paper/reproduction_plan.h"

#include <algorithm>
#include <cmath>
#include <functional>

namespace swingplate::paper {
namespace {

struct CurveSpec {
  const char* label;
  double dl, db;
};
constexpr CurveSpec kCurves[5] = {
    {"curve 1 (Dl = 0, Db = 0)", 0.0, 0.0},
    {"curve 2 (Dl = -0.1 mm, Db = 0)", -1e-4, 0.0},
    {"curve 3 (Dl = -0.1 mm, Db = 0.5 m)", -1e-4, 0.5},
    {"curve 4 (Dl = +0.1 mm, Db = 0.5 m)", 1e-4, 0.5},
    {"curve 5 (Dl = +0.1 mm, Db = 0)", 1e-4, 0.0},
};
// The friction values of the three Figure 4 families (items 2, 5, 6).
constexpr double kFamilyRadius[3] = {0.025, 0.05, 0.025};
constexpr double kFamilyTorque[3] = {0.0, 0.0, 100.0};
constexpr double kDamping[5] = {0.3, 0.2, 0.1, 0.01, 0.005};

std::vector<Figure4Curve> MakeCurves(const std::vector<double>& grid, double r, double m0) {
  std::vector<Figure4Curve> curves;
  for (const CurveSpec& spec : kCurves) {
    Figure4Curve c;
    c.label = spec.label;
    c.delta_l = spec.dl;
    c.delta_b = spec.db;
    c.friction_radius = r;
    c.friction_torque = m0;
    c.stiffness = grid;
    curves.push_back(std::move(c));
  }
  return curves;
}

}  // namespace

const char* PresetName(int index) { return index == 0 ? "paper_reproduction" : "as_printed"; }

bool FigureRow::Within(int preset) const {
  return tolerance > 0.0 && std::abs(computed[preset] - paper) <= tolerance * (1.0 + 1e-9);
}

std::vector<double> StiffnessGrid(int points) {
  std::vector<double> grid;
  for (int i = 0; i < points; ++i)
    grid.push_back(5e7 + (6.5e8 - 5e7) * i / std::max(1, points - 1));
  return grid;
}

size_t ReproductionPlan::Add(double c, double dl, double db, double d, double r, double m0) {
  const size_t first = cases_.size();
  for (int p = 0; p < kPresets; ++p) cases_.push_back({p, c, dl, db, d, r, m0});
  return first;
}

ReproductionPlan::ReproductionPlan(int stiffness_points) : grid_(StiffnessGrid(stiffness_points)) {
  for (int f = 0; f < 3; ++f) {
    for (const CurveSpec& curve : kCurves) {
      std::vector<size_t> ids;
      for (double c : grid_)
        ids.push_back(Add(c, curve.dl, curve.db, 0.1, kFamilyRadius[f], kFamilyTorque[f]));
      curve_ids_[f].push_back(std::move(ids));
    }
  }
  item1_ = Add(5e8, 0.0, 0.0);
  item1_db_ = Add(5e8, 0.0, 0.5);
  for (int i = 0; i < 5; ++i) item3_[i] = Add(5e8, 1e-4, 0.0, kDamping[i]);
}

Reproduction ReproductionPlan::Evaluate(const std::vector<RunMeasures>& results) const {
  Reproduction rep;
  rep.scenarios = static_cast<long>(cases_.size());
  const std::vector<double>& grid = grid_;
  std::vector<Figure4Curve>* families[3] = {&rep.figure4, &rep.figure4_r050, &rep.figure4_m0_100};
  for (int f = 0; f < 3; ++f) {
    *families[f] = MakeCurves(grid, kFamilyRadius[f], kFamilyTorque[f]);
    for (size_t k = 0; k < families[f]->size(); ++k) {
      Figure4Curve& curve = (*families[f])[k];
      for (int p = 0; p < kPresets; ++p) {
        for (size_t id : curve_ids_[f][k]) {
          curve.delta_phi1[p].push_back(results[id + static_cast<size_t>(p)].delta_phi1_percent);
          curve.status[p].push_back(results[id + static_cast<size_t>(p)].status);
        }
      }
    }
  }
  const auto at = [&results](size_t id) {
    return [&results, id](int p) -> const RunMeasures& {
      return results[id + static_cast<size_t>(p)];
    };
  };
  const auto row = [&](std::string item, std::string quantity, std::string condition,
                       std::string unit, double paper, double tolerance,
                       const std::function<double(int)>& computed, std::string note = {}) {
    FigureRow r{std::move(item),
                std::move(quantity),
                std::move(condition),
                std::move(unit),
                paper,
                tolerance,
                {0, 0},
                std::move(note)};
    for (int p = 0; p < kPresets; ++p) r.computed[p] = computed(p);
    rep.rows.push_back(std::move(r));
  };
  const auto nearest = [&grid](double c) {
    return static_cast<size_t>(
        std::min_element(grid.begin(), grid.end(),
                         [c](double a, double b) { return std::abs(a - c) < std::abs(b - c); }) -
        grid.begin());
  };

  // Item 1.
  const std::string c1 = "c = 5e8, Dl = 0, Db = 0, D = 0.1, r = 0.025, M0 = 0";
  row("1", "tau (last step with phi1dot > 0)", c1, "s", 1.016, 1e-3,
      [&](int p) { return at(item1_)(p).tau_last_step_s; });
  row("1", "phi1(tau)", c1, "deg", 23.4249, 0.002,
      [&](int p) { return at(item1_)(p).phi1_tau_deg; });
  row("1", "Delta phi1", c1, "%", 21.92, 0.01,
      [&](int p) { return at(item1_)(p).delta_phi1_percent; });
  row("1", "Delta phi1", "Db = 0.5 m, otherwise as above", "%", 21.92, 0.01,
      [&](int p) { return at(item1_db_)(p).delta_phi1_percent; });

  // Item 2: Figure 4's shape statements.
  row(
      "2", "curve 1 Delta phi1, worst over c = 5e7..6.5e8", "Dl = 0, Db = 0", "%", 21.92, 0.01,
      [&](int p) {  // curve 1's value farthest from 21.92 over the grid
        double farthest = rep.figure4[0].delta_phi1[p][0];
        for (double d : rep.figure4[0].delta_phi1[p])
          if (std::abs(d - 21.92) > std::abs(farthest - 21.92)) farthest = d;
        return farthest;
      },
      "flat: stiffness has no influence with perfect lengths");
  row("2", "curves 2-5 rising with c (count)", "Dl = -0.1 mm / +0.1 mm, Db = 0 / 0.5 m", "", 4.0,
      0.5, [&](int p) {
        int n = 0;  // Dl != 0 curves that rise with c (flat within 0.01 % at low c)
        for (size_t k = 1; k < 5; ++k) {
          const std::vector<double>& d = rep.figure4[k].delta_phi1[p];
          bool up = d.back() > d.front() + 10.0;
          for (size_t i = 1; i < d.size(); ++i) up &= d[i] >= d[i - 1] - 0.01;
          n += up ? 1 : 0;
        }
        return double(n);
      });
  const size_t c5e8 = nearest(5e8);
  row("2", "curve 5 Delta phi1 at c = " + std::to_string(static_cast<long>(grid[c5e8])),
      "Dl = +0.1 mm, Db = 0", "%", 51.4, 0.1,
      [&](int p) { return rep.figure4[4].delta_phi1[p][c5e8]; });

  // Item 3.
  const double tau3[5] = {1.016, 1.015, 1.014, 1.015, 1.016};
  const double phi3[5] = {14.5702, 14.5705, 14.5712, 14.5666, 14.5513};
  const double rate3[5] = {1.2067, 1.2068, 1.2068, 1.2067, 1.2063};
  for (int i = 0; i < 5; ++i) {
    const size_t id = item3_[i];
    const std::string cond =
        "c = 5e8, Dl = +0.1 mm, Db = 0, D = " + std::to_string(kDamping[i]).substr(0, 5);
    row("3", "tau (last step with phi1dot > 0)", cond, "s", tau3[i], 1e-3,
        [&, id](int p) { return at(id)(p).tau_last_step_s; });
    row("3", "phi1(tau)", cond, "deg", phi3[i], 0.002,
        [&, id](int p) { return at(id)(p).phi1_tau_deg; });
    row("3", "max phi1dot", cond, "rad/s", rate3[i], 1e-4,
        [&, id](int p) { return at(id)(p).max_phi1_dot_rad_s; });
  }
  // Item 4, smooth N2 (D = 0.1, 0.2, 0.3 are item3_[2], [1], [0]).
  const int smooth[3] = {2, 1, 0};
  const double osc_phi[3] = {-29.2432, -29.7904, -29.8681};
  const double osc_frac[3] = {0.083, 0.043, 0.034};
  const double rise[3] = {23749.06, 23602.97, 23585.49};
  const double nmax[3] = {30184.20, 30184.08, 30184.04};
  const double nend[3] = {29999.44, 29999.37, 28866.81};
  for (int i = 0; i < 3; ++i) {
    const size_t id = item3_[smooth[i]];
    const std::string cond =
        "c = 5e8, Dl = +0.1 mm, D = " + std::to_string(kDamping[smooth[i]]).substr(0, 3);
    row("4", "N2 oscillatory interval ends at phi1", cond, "deg", osc_phi[i], 0.002,
        [&, id](int p) { return at(id)(p).n2_oscillation_end_phi1_deg; });
    row("4", "  ... at t / tau", cond, "", osc_frac[i], 0.0015,
        [&, id](int p) { return at(id)(p).n2_oscillation_end_time_s / at(id)(p).tau_last_step_s; });
    row("4", "N2 at the start of the smooth rise", cond, "N", rise[i], 1.0,
        [&, id](int p) { return at(id)(p).n2_rise_start_n; });
    row("4", "N2 maximum", cond, "N", nmax[i], 1.0,
        [&, id](int p) { return at(id)(p).n2_maximum_n; });
    if (i < 2) {
      row("4", "N2 at the end (before the friction signs flip)", cond, "N", nend[i], 1.0,
          [&, id](int p) { return at(id)(p).n2_end_value_n; });
    } else {
      row(
          "4", "N2 at the end (at tau, after the flip)", cond, "N", nend[i], 5.0,
          [&, id](int p) { return at(id)(p).n2_last_n; },
          "the paper's D = 0.3 value is the sample at its tau step, after the friction signs "
          "flipped");
    }
  }
  // Item 4, oscillating N2 (D = 0.01 and 0.005: item3_[3], [4]); only within a few %.
  const double omin[2] = {-19073.48, -20744.00}, omax[2] = {64150.38, 65191.47};
  const double omean[2] = {30188.15, 30264.28}, oamp[2] = {162.22, 2167.92};
  const double emean[2] = {29999.76, 30013.11}, eamp[2] = {36.58, 917.63};
  const std::string h_note =
      "depends on h: RK4 at h = 1e-3 damps the member modes numerically (docs/model.md)";
  for (int i = 0; i < 2; ++i) {
    const size_t id = item3_[3 + i];
    const std::string cond = "c = 5e8, Dl = +0.1 mm, D = " + std::string(i == 0 ? "0.01" : "0.005");
    row(
        "4", "N2 minimum", cond, "N", omin[i], 0.03 * std::abs(omin[i]),
        [&, id](int p) { return at(id)(p).n2_min_n; }, h_note);
    row(
        "4", "N2 maximum", cond, "N", omax[i], 0.03 * omax[i],
        [&, id](int p) { return at(id)(p).n2_max_n; }, h_note);
    row(
        "4", "N2 largest mean", cond, "N", omean[i], 0.01 * omean[i],
        [&, id](int p) { return at(id)(p).n2_max_mean_n; }, h_note);
    row(
        "4", "N2 amplitude there", cond, "N", oamp[i], 0.1 * oamp[i],
        [&, id](int p) { return at(id)(p).n2_amplitude_at_max_mean_n; }, h_note);
    row(
        "4", "N2 mean at the end", cond, "N", emean[i], 0.01 * emean[i],
        [&, id](int p) { return at(id)(p).n2_end_mean_n; }, h_note);
    row(
        "4", "N2 amplitude at the end", cond, "N", eamp[i], 0.1 * eamp[i],
        [&, id](int p) { return at(id)(p).n2_end_amplitude_n; }, h_note);
  }
  // Item 5: r = 0.05 m.
  row("5", "curve 1 Delta phi1", "r = 0.05 m, c = 5e7..6.5e8 (mean)", "%", 42.65, 0.01, [&](int p) {
    double sum = 0.0;
    for (double d : rep.figure4_r050[0].delta_phi1[p]) sum += d;
    return sum / double(grid.size());
  });
  // The linear intervals: every curve is linear in c there, and no r = 0.05 m run locks yet.
  const size_t lo = nearest(2.25e8), hi = nearest(4.5e8);
  for (size_t k = 1; k < 5; ++k) {
    row(
        "5", "slope ratio r = 0.05 / r = 0.025, " + rep.figure4[k].label,
        "linear interval c = 2.25e8..4.5e8", "", 2.0, 0.3,
        [&, k](int p) {
          const double s1 = rep.figure4[k].delta_phi1[p][hi] - rep.figure4[k].delta_phi1[p][lo];
          const double s2 =
              rep.figure4_r050[k].delta_phi1[p][hi] - rep.figure4_r050[k].delta_phi1[p][lo];
          return s2 / s1;
        },
        "the paper: \"approximately a two times increase of the slopes\"");
  }
  row(
      "5", "runs reported as friction locking (plate stops early)", "r = 0.05 m, all curves", "",
      0.0, 0.0,
      [&](int p) {
        int n = 0;
        for (const Figure4Curve& curve : rep.figure4_r050)
          for (const std::string& s : curve.status[p]) n += s == "friction_locking" ? 1 : 0;
        return double(n);
      },
      "reading 5: the paper avoided these; the solver reports them");
  // Item 6: M0 = 100 N m.
  row(
      "6", "shift of curve 1", "r = 0.025, M0 = 100 N m", "%", 16.50, 0.01,
      [&](int p) {
        return rep.figure4_m0_100[0].delta_phi1[p][c5e8] - rep.figure4[0].delta_phi1[p][c5e8];
      },
      "NOT reproduced: the model as written gives about +7.8 % (six hinges x 100 N m over the "
      "swing); "
      "the paper's shift would need M0 of about 212 N m (docs/model.md reading 6)");
  return rep;
}

}  // namespace swingplate::paper
