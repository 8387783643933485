#pragma once
// What the two axial prototypes (axial_exponential.hpp, axial_imex.hpp) share: the state, time and step of odeint's
// stepper interface that the step levers and simulate.cpp's dense-output loop call, and whether the step's first
// derivative is known (first same as last).
namespace dtes::deployment::detail {

template <class State>
class AxialStepperClock {
 public:
  void initialize(const State& x, double t, double dt) {
    x_ = x;
    t_ = t;
    dt_ = dt;
    have_f_ = false;
  }
  double current_time() const { return t_; }
  double current_time_step() const { return dt_; }
  const State& current_state() const { return x_; }

 protected:
  State x_{};
  double t_ = 0, dt_ = 0;
  bool have_f_ = false;
};

}  // namespace dtes::deployment::detail
