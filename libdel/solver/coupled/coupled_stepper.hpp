#pragma once
// What the coupled run (CoupledRun, coupled_run_phases.hpp) needs of a time stepper, so that it
// holds either scheme: the explicit five-stage DEL step (CoupledSystem, docs/method.md section 7)
// or the dual time-stepping step (DualSystem, docs/method.md section 9).
#include <memory>
#include <utility>

#include "libdel/solver/coupled/coupled_system.hpp"

namespace del::coupled {

/// Inner (pseudo-time) convergence of the last step; zero for the explicit scheme.
struct InnerStats {
  int iterations = 0;  ///< pseudo iterations of the step
  double drop = 0;     ///< last residual over the first of the step
  int couplings = 0;   ///< plate and mesh updates inside the step
};

class CoupledStepper {
 public:
  virtual ~CoupledStepper() = default;
  [[nodiscard]] virtual bool rigid() const = 0;
  virtual void set_state(const CoupledState& s) = 0;
  [[nodiscard]] virtual CoupledState state() const = 0;
  /// The state at the start of the last step (a checkpoint after a failed step holds it).
  [[nodiscard]] virtual const CoupledState& step_start() const = 0;
  /// The step the scheme takes (explicit: the stable step; dual: its fixed physical step).
  [[nodiscard]] virtual double stable_time_step(double plate_dt) = 0;
  /// One step; throws del::Error (Exit::compute) on an inverted cell or a non-physical flow.
  virtual void step(double dt) = 0;
  [[nodiscard]] virtual double time() const = 0;
  [[nodiscard]] virtual long step_count() const = 0;
  [[nodiscard]] virtual const fluid::State& flow_state() const = 0;
  [[nodiscard]] virtual const Points3& positions() const = 0;
  [[nodiscard]] virtual const corotational::PlateState& plate_state() const = 0;
  [[nodiscard]] virtual const CoupledEnergies& energies() const = 0;
  [[nodiscard]] virtual const motion::VolumeReport& volumes() const = 0;
  [[nodiscard]] virtual const CoupledTimings& timings() const = 0;
  /// Density residual RMS shown in the history (explicit: of the last stage 1; dual: the last
  /// inner iteration's unsteady residual).
  [[nodiscard]] virtual double residual() const = 0;
  [[nodiscard]] virtual InnerStats inner() const { return {}; }
};

/// The explicit scheme behind the interface (CoupledSystem unchanged).
class ExplicitStepper final : public CoupledStepper {
 public:
  template <class... Args>
  explicit ExplicitStepper(Args&&... args) : sys_(std::forward<Args>(args)...) {}
  [[nodiscard]] bool rigid() const override { return sys_.rigid(); }
  void set_state(const CoupledState& s) override { sys_.set_state(s); }
  [[nodiscard]] CoupledState state() const override { return sys_.state(); }
  [[nodiscard]] const CoupledState& step_start() const override { return sys_.step_start(); }
  [[nodiscard]] double stable_time_step(double plate_dt) override { return sys_.stable_time_step(plate_dt); }
  void step(double dt) override { sys_.step(dt); }
  [[nodiscard]] double time() const override { return sys_.time(); }
  [[nodiscard]] long step_count() const override { return sys_.step_count(); }
  [[nodiscard]] const fluid::State& flow_state() const override { return sys_.flow_state(); }
  [[nodiscard]] const Points3& positions() const override { return sys_.positions(); }
  [[nodiscard]] const corotational::PlateState& plate_state() const override { return sys_.plate_state(); }
  [[nodiscard]] const CoupledEnergies& energies() const override { return sys_.energies(); }
  [[nodiscard]] const motion::VolumeReport& volumes() const override { return sys_.volumes(); }
  [[nodiscard]] const CoupledTimings& timings() const override { return sys_.timings(); }
  [[nodiscard]] double residual() const override { return sys_.flow().residual_rms(); }

 private:
  mutable CoupledSystem sys_;  // flow() is non-const in CoupledSystem
};

}  // namespace del::coupled
