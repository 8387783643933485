#pragma once
// Prototype (issue #24 item 2; measured by BM_DeploymentStepLevers/Imex): an additive (IMEX) Runge–Kutta 5(4) step,
// implicit on the massless model's axial stretch–damping block only, explicit on everything else.
//
// f = f_E + f_I with f_I the tension and stretch rate, linear in the axial pair about the law's (l₀, l̇₀)
// (src/two_body.hpp; open-loop law, no damper, taut):
//   f_I(t, u) = (l̇ − l̇₀, a21(l − l₀) + a22(l̇ − l̇₀)) = (l̇ − l̇₀, −T/m_r) on (l, l̇), 0 elsewhere,
//   a21 = −(EA/l₀ − cA l̇₀/l₀²)/m_r, a22 = −cA/(m_r l₀);  f_E = f − f_I (l̇₀ on l, the gravity gradient, |w|² … on l̇).
// The method: Kennedy & Carpenter's ARK5(4)8L[2]SA (C. A. Kennedy, M. H. Carpenter, Appl. Numer. Math. 44 (2003)
// 139–181): an 8-stage explicit tableau paired with an L-stable, stiffly accurate ESDIRK (γ = 41/200), one b, an
// embedded 4th-order d. The coefficients as tabulated there; python/bench/ark548_order_conditions.py checks them
// (every two-coloured tree to order 5, the embedding to order 4: residuals ≤ 3e-16). Each implicit stage
// Y = Z + hγ f_I(tᵢ, Y) solves the 2×2 block exactly:
//   v = (Z_v + hγ a21 (Z_l − l₀ − hγ l̇₀) − hγ a22 l̇₀)/(1 − hγ a22 − (hγ)² a21),  l = Z_l + hγ (v − l̇₀).
// Measured (MODEL.md §2.1): 7 577 steps on the baseline at 1e-8 against Dormand–Prince's 5 091; not used by the run.
#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "axial_stepper_clock.hpp"

namespace dtes::deployment::detail {

struct Ark548Tableau {
  static constexpr int s = 8;
  static constexpr double gamma = 41.0 / 200.0;
  std::array<std::array<double, 8>, 8> ae{}, ai{};
  std::array<double, 8> b{}, d{}, c{};
};

inline const Ark548Tableau& ark548() {
  static const Ark548Tableau t = [] {
    Ark548Tableau k;
    auto& E = k.ae;
    E[1][0] = 41.0 / 100.0;
    E[2][0] = 367902744464.0 / 2072280473677.0;
    E[2][1] = 677623207551.0 / 8224143866563.0;
    E[3][0] = 1268023523408.0 / 10340822734521.0;
    E[3][2] = 1029933939417.0 / 13636558850479.0;
    E[4][0] = 14463281900351.0 / 6315353703477.0;
    E[4][2] = 66114435211212.0 / 5879490589093.0;
    E[4][3] = -54053170152839.0 / 4284798021562.0;
    E[5][0] = 14090043504691.0 / 34967701212078.0;
    E[5][2] = 15191511035443.0 / 11219624916014.0;
    E[5][3] = -18461159152457.0 / 12425892160975.0;
    E[5][4] = -281667163811.0 / 9011619295870.0;
    E[6][0] = 19230459214898.0 / 13134317526959.0;
    E[6][2] = 21275331358303.0 / 2942455364971.0;
    E[6][3] = -38145345988419.0 / 4862620318723.0;
    E[6][4] = -1.0 / 8.0;
    E[6][5] = -1.0 / 8.0;
    E[7][0] = -19977161125411.0 / 11928030595625.0;
    E[7][2] = -40795976796054.0 / 6384907823539.0;
    E[7][3] = 177454434618887.0 / 12078138498510.0;
    E[7][4] = 782672205425.0 / 8267701900261.0;
    E[7][5] = -69563011059811.0 / 9646580694205.0;
    E[7][6] = 7356628210526.0 / 4942186776405.0;
    auto& I = k.ai;
    const double g = Ark548Tableau::gamma;
    I[1][0] = 41.0 / 200.0;
    I[2][0] = 41.0 / 400.0;
    I[2][1] = -567603406766.0 / 11931857230679.0;
    I[3][0] = 683785636431.0 / 9252920307686.0;
    I[3][2] = -110385047103.0 / 1367015193373.0;
    I[4][0] = 3016520224154.0 / 10081342136671.0;
    I[4][2] = 30586259806659.0 / 12414158314087.0;
    I[4][3] = -22760509404356.0 / 11113319521817.0;
    I[5][0] = 218866479029.0 / 1489978393911.0;
    I[5][2] = 638256894668.0 / 5436446318841.0;
    I[5][3] = -1179710474555.0 / 5321154724896.0;
    I[5][4] = -60928119172.0 / 8023461067671.0;
    I[6][0] = 1020004230633.0 / 5715676835656.0;
    I[6][2] = 25762820946817.0 / 25263940353407.0;
    I[6][3] = -2161375909145.0 / 9755907335909.0;
    I[6][4] = -211217309593.0 / 5846859502534.0;
    I[6][5] = -4269925059573.0 / 7827059040749.0;
    k.b = {-872700587467.0 / 9133579230613.0, 0, 0, 22348218063261.0 / 9555858737531.0,
           -1143369518992.0 / 8141816002931.0, -39379526789629.0 / 19018526304540.0,
           32727382324388.0 / 42900044865799.0, 41.0 / 200.0};
    for (int j = 0; j < 7; ++j) I[7][j] = k.b[j];
    for (int i = 1; i < 8; ++i) I[i][i] = g;
    k.d = {-975461918565.0 / 9796059967033.0, 0, 0, 78070527104295.0 / 32432590147079.0,
           -548382580838.0 / 3424219808633.0, -33438840321285.0 / 15594753105479.0,
           3629800801594.0 / 4656183773603.0, 4035322873751.0 / 18575991585200.0};
    k.c = {0, 41.0 / 100.0, 2935347310677.0 / 11292855782101.0, 1426016391358.0 / 7196633302097.0, 92.0 / 100.0,
           24.0 / 100.0, 3.0 / 5.0, 1.0};
    return k;
  }();
  return t;
}

// The stepper, with the interface of odeint's steppers that the step levers use. State: a std::array; the axial
// pair at indices IL (l) and IL + 1 (l̇). The system: sys(x, dxdt, t) and sys.axial_block(x, t) → {a21, a22}.
template <class State, class Checker, int IL>
class AxialImexARK : public AxialStepperClock<State> {
  using Base = AxialStepperClock<State>;
  using Base::x_, Base::t_, Base::dt_, Base::have_f_;

 public:
  using Base::initialize, Base::current_time, Base::current_time_step, Base::current_state;
  static constexpr int IV = IL + 1;
  explicit AxialImexARK(Checker c) : checker_(c) {}


  template <class System>
  std::pair<double, double> do_step(System& sys) {
    if (!have_f_) {
      first_stage(sys, x_, t_, fe_[0], fi_[0]);
      have_f_ = true;
    }
    for (int attempt = 0;; ++attempt) {
      const double h = dt_;
      const double err = try_step(sys, h);
      if (attempt > 500) throw std::runtime_error("AxialImexARK: the step was rejected 500 times");
      if (err <= 1.0) {
        const double t_old = t_;
        x_ = x_new_;
        t_ += h;
        first_stage(sys, x_, t_, fe_[0], fi_[0]);
        dt_ = h * std::clamp(0.9 * std::pow(std::max(err, 1e-10), -0.2), 0.2, 5.0);  // err ∝ h⁵
        return {t_old, t_};
      }
      dt_ = h * std::max(0.9 * std::pow(err, -0.2), 0.2);
    }
  }

 public:
  // One trial step of size h from the initialized state, not taken (the step levers' local-error probe).
  const State& trial_state() const { return x_new_; }
  const State& trial_error() const { return err_; }
  template <class System>
  double trial(System& sys, double h) {
    first_stage(sys, x_, t_, fe_[0], fi_[0]);
    return try_step(sys, h);
  }

 private:
  template <class System>
  void first_stage(System& sys, const State& y, double t, State& fe, State& fi) const {
    const auto [a21, a22, lr, vr] = sys.axial_affine(y, t);
    sys(y, fe, t);
    fi.fill(0.0);
    fi[IL] = y[IV] - vr;
    fi[IV] = a21 * (y[IL] - lr) + a22 * (y[IV] - vr);
    fe[IL] -= fi[IL];
    fe[IV] -= fi[IV];
  }
  template <class System>
  double try_step(System& sys, double h) {
    const Ark548Tableau& k = ark548();
    const double hg = h * Ark548Tableau::gamma;
    for (int i = 1; i < Ark548Tableau::s; ++i) {
      State z = x_;
      for (int j = 0; j < i; ++j) {
        const double ae = h * k.ae[i][j], ai = h * k.ai[i][j];
        for (std::size_t n = 0; n < z.size(); ++n) z[n] += ae * fe_[j][n] + ai * fi_[j][n];
      }
      const double ti = t_ + k.c[i] * h;
      const auto [a21, a22, lr, vr] = sys.axial_affine(z, ti);
      const double v = (z[IV] + hg * a21 * (z[IL] - lr - hg * vr) - hg * a22 * vr) / (1.0 - hg * a22 - hg * hg * a21);
      z[IL] += hg * (v - vr);
      z[IV] = v;
      sys(z, fe_[i], ti);
      fi_[i].fill(0.0);
      fi_[i][IL] = z[IV] - vr;
      fi_[i][IV] = a21 * (z[IL] - lr) + a22 * (z[IV] - vr);
      fe_[i][IL] -= fi_[i][IL];
      fe_[i][IV] -= fi_[i][IV];
    }
    State err;
    x_new_ = x_;
    err.fill(0.0);
    for (int j = 0; j < Ark548Tableau::s; ++j) {
      const double bj = h * k.b[j], ej = h * (k.b[j] - k.d[j]);
      for (std::size_t n = 0; n < x_new_.size(); ++n) {
        const double fj = fe_[j][n] + fi_[j][n];
        x_new_[n] += bj * fj;
        err[n] += ej * fj;
      }
    }
    err_ = err;
    State f0;
    for (std::size_t n = 0; n < f0.size(); ++n) f0[n] = fe_[0][n] + fi_[0][n];
    const double e = checker_.error(x_, f0, err, h);
    return e;
  }

  Checker checker_;
  State x_new_{}, err_{};
  std::array<State, 8> fe_{}, fi_{};
};

}  // namespace dtes::deployment::detail
