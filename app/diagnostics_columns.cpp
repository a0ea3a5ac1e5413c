#include "app/diagnostics_columns.hpp"

#include <array>

namespace fipsph {

namespace {

// the per-fluid columns read both tables by the same fluid index
static_assert(EnergyLedger::kPhaseSlots == StepDiagnostics::kPhaseSlots);

using R = const StepRecord&;
ColumnValue count(std::int64_t v) { return v; }
ColumnValue real(double v) { return v; }

constexpr std::array kColumns{
    DiagnosticsColumn{"step", "-", [](R r) { return count(r.step.step); }},
    DiagnosticsColumn{"time", "s", [](R r) { return real(r.step.time); }},
    DiagnosticsColumn{"dt", "s", [](R r) { return real(r.step.dt); }},
    DiagnosticsColumn{"kinetic_energy", "J/m", [](R r) { return real(r.diag.kinetic); }},
    DiagnosticsColumn{"potential_energy", "J/m", [](R r) { return real(r.diag.potential); }},
    DiagnosticsColumn{"total_energy", "J/m", [](R r) { return real(r.diag.total); }},
    DiagnosticsColumn{"energy_drift", "-", [](R r) { return real(r.diag.energyDrift); }},
    DiagnosticsColumn{"volume_error_mean", "-", [](R r) { return real(r.diag.volumeErrorMean); }},
    DiagnosticsColumn{"volume_error_max", "-", [](R r) { return real(r.diag.volumeErrorMax); }},
    DiagnosticsColumn{"momentum_x", "kg/s per m", [](R r) { return real(r.diag.momentumX); }},
    DiagnosticsColumn{"momentum_y", "kg/s per m", [](R r) { return real(r.diag.momentumY); }},
    DiagnosticsColumn{"max_speed", "m/s", [](R r) { return real(r.diag.maxSpeed); }},
    DiagnosticsColumn{"surface_particles", "-", [](R r) { return count(r.step.surfaceParticles); }},
    DiagnosticsColumn{"ppe_iterations", "-", [](R r) { return count(r.step.solve.iterations); }},
    DiagnosticsColumn{"ppe_residual", "-", [](R r) { return real(r.step.solve.relativeResidual); }},
    DiagnosticsColumn{"ppe_setup_seconds", "s", [](R r) { return real(r.step.solve.setupSeconds); }},
    DiagnosticsColumn{"ppe_solve_seconds", "s", [](R r) { return real(r.step.solve.solveSeconds); }},
    DiagnosticsColumn{"ppe_converged", "0/1", [](R r) { return count(r.step.solve.converged ? 1 : 0); }},
    DiagnosticsColumn{"stabilisation_activations", "-", [](R r) { return count(r.step.stabilisation.activations); }},
    DiagnosticsColumn{"min_pair_distance_over_d", "-",
                      [](R r) { return real(r.step.stabilisation.minPairDistance / r.d); }},
    DiagnosticsColumn{"extra_unknowns", "-", [](R r) { return count(r.model.extraUnknowns); }},
    DiagnosticsColumn{"scattered_particles", "-", [](R r) { return count(r.diag.scattered); }},
    DiagnosticsColumn{"mixed_particles", "-", [](R r) { return count(r.diag.mixed); }},
    DiagnosticsColumn{"density_mismatch_max", "-", [](R r) { return real(r.densityMismatch); }},
    // where a break starts: the particle the stabilisation (and the shifting) moved furthest,
    // its phase and neighbours
    DiagnosticsColumn{"stabilisation_max_over_d", "-", [](R r) { return real(r.step.stabilisationMax.displacementOverD); }},
    DiagnosticsColumn{"stabilisation_max_gid", "-", [](R r) { return count(r.step.stabilisationMax.gid); }},
    DiagnosticsColumn{"stabilisation_max_phase", "-", [](R r) { return count(r.step.stabilisationMax.phase); }},
    DiagnosticsColumn{"stabilisation_max_same_phase_neighbours", "-",
                      [](R r) { return count(r.step.stabilisationMax.samePhaseNeighbours); }},
    DiagnosticsColumn{"stabilisation_max_other_phase_neighbours", "-",
                      [](R r) { return count(r.step.stabilisationMax.otherPhaseNeighbours); }},
    DiagnosticsColumn{"shifting_max_over_d", "-", [](R r) { return real(r.step.shiftingMax.displacementOverD); }},
    DiagnosticsColumn{"shifting_max_gid", "-", [](R r) { return count(r.step.shiftingMax.gid); }},
    DiagnosticsColumn{"shifting_max_phase", "-", [](R r) { return count(r.step.shiftingMax.phase); }},
    DiagnosticsColumn{"shifting_max_same_phase_neighbours", "-",
                      [](R r) { return count(r.step.shiftingMax.samePhaseNeighbours); }},
    DiagnosticsColumn{"max_pressure_acceleration", "m/s^2", [](R r) { return real(r.step.maxPressureAcceleration); }},
    DiagnosticsColumn{"step_rejections", "-", [](R r) { return count(r.step.rejections); }},
    // the energy ledger (core/energy_ledger.hpp): this step's change of E by stage
    DiagnosticsColumn{"energy_change", "J/m", [](R r) { return real(r.step.energy.total()); }},
    DiagnosticsColumn{"energy_body_force", "J/m", [](R r) { return real(r.step.energy.stage(LedgerStage::BodyForce)); }},
    DiagnosticsColumn{"energy_viscosity", "J/m", [](R r) { return real(r.step.energy.stage(LedgerStage::Viscosity)); }},
    DiagnosticsColumn{"energy_other_effects", "J/m", [](R r) { return real(r.step.energy.stage(LedgerStage::OtherEffects)); }},
    DiagnosticsColumn{"energy_pressure", "J/m", [](R r) { return real(r.step.energy.stage(LedgerStage::Pressure)); }},
    DiagnosticsColumn{"energy_pressure_source", "J/m", [](R r) { return real(r.step.energy.stage(LedgerStage::PressureSource)); }},
    DiagnosticsColumn{"energy_pressure_rest", "J/m", [](R r) { return real(r.step.energy.pressureRest()); }},
    DiagnosticsColumn{"energy_stabilisation", "J/m", [](R r) { return real(r.step.energy.stage(LedgerStage::Stabilisation)); }},
    DiagnosticsColumn{"energy_shifting", "J/m", [](R r) { return real(r.step.energy.stage(LedgerStage::Shifting)); }},
};

constexpr std::array kPerFluid{
    PerFluidColumn{"scattered_", "-", [](R r, int f) { return count(r.diag.scatteredByPhase[f]); }},
    PerFluidColumn{"kinetic_energy_", "J/m", [](R r, int f) { return real(r.diag.kineticByPhase[f]); }},
    PerFluidColumn{"energy_change_", "J/m", [](R r, int f) { return real(r.step.energy.total(f)); }},
    PerFluidColumn{"energy_body_force_", "J/m", [](R r, int f) { return real(r.step.energy.stage(LedgerStage::BodyForce, f)); }},
    PerFluidColumn{"energy_viscosity_", "J/m", [](R r, int f) { return real(r.step.energy.stage(LedgerStage::Viscosity, f)); }},
    PerFluidColumn{"energy_pressure_", "J/m", [](R r, int f) { return real(r.step.energy.stage(LedgerStage::Pressure, f)); }},
    PerFluidColumn{"energy_pressure_source_", "J/m", [](R r, int f) { return real(r.step.energy.stage(LedgerStage::PressureSource, f)); }},
    PerFluidColumn{"energy_stabilisation_", "J/m", [](R r, int f) { return real(r.step.energy.stage(LedgerStage::Stabilisation, f)); }},
    PerFluidColumn{"energy_shifting_", "J/m", [](R r, int f) { return real(r.step.energy.stage(LedgerStage::Shifting, f)); }},
};

}  // namespace

std::span<const DiagnosticsColumn> diagnosticsColumns() { return kColumns; }
std::span<const PerFluidColumn> perFluidColumns() { return kPerFluid; }

}  // namespace fipsph
