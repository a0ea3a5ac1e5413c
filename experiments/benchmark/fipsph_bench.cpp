// fipsph_bench: what a step costs, stage by stage, and how it scales (docs/performance.md).
//
//   fipsph_bench stages  [--case NAME] [--sizes 10000,40000,...] [--steps K|auto] [--warmup W]
//                        [--set key=value ...] [--csv FILE]
//   fipsph_bench solvers [--case NAME] [--sizes ...] [--warmup W] [--csv FILE]
//                        [--methods CG,GMRES,BICGSTAB] [--preconditioners jacobi,sgs,riluk,muelu]
//
// Cases (built from the experiment scenes, resolution chosen for N fluid particles):
//   dam_break  single-phase dam break, 1 m x 2 m column in a 4 m x 3 m tank
//              (experiments/dam_break_large/scene.yaml; d = 1/m with m = round(sqrt(N / 2)))
//   drop_fip, drop_plain   the 1:1000 oscillating drop (experiments/oscillating_drop/full.yaml;
//              fluid area pi m^2, d = sqrt(pi / N)) with FIP or plain multiphase
//   bubbles_fip, bubbles_plain   the 1000:100 rising bubbles (experiments/rising_bubbles/scene.yaml;
//              0.8 m x 1.6 m of fluid, d = 0.1/m m with m = round(sqrt(N / 128)))
//
// `stages` runs W warm-up steps (neighbour lists, preconditioner and first-touch costs), then
// K timed steps, and reports microseconds per particle-step for every stage of the loop plus
// one VTU frame per step (the "output" row, written to the system temp directory), the whole
// step, particle-steps per second and the fitted exponent b of seconds-per-step ~ N^b.
// `solvers` takes the PPE of the last warm-up step (a real one) and solves it with every
// Krylov method x preconditioner pair, from zero and from the previous step's pressure.
// Timings are wall-clock on whatever else runs on the machine: run it on an idle one.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>
#include <sys/resource.h>

#include <fmt/format.h>

#include "app/io/vtu_writer.hpp"
#include "app/run/gathered_state.hpp"
#include "core/isph_stepper.hpp"
#include "core/memory_policy.hpp"
#include "core/parallel/distributed_domain.hpp"
#include "core/particle_generation.hpp"
#include "core/scene/scene_parser.hpp"
#include "solvers/pressure_solver.hpp"
#include "strategies/registry.hpp"
#include "strategies/run_parts.hpp"

#ifndef FIPSPH_SOURCE_DIR
#define FIPSPH_SOURCE_DIR "."
#endif

namespace {

using namespace fipsph;
using Clock = std::chrono::steady_clock;

struct Options {
  std::string command;
  std::string caseName = "dam_break";
  std::vector<long> sizes = {10000, 40000, 160000, 640000};
  int steps = 0;   // 0: auto, about 2e6 particle-steps per size (5 to 200 steps)
  int warmup = 3;
  std::vector<std::string> overrides;
  std::string csv;
  std::vector<std::string> methods = {"CG", "GMRES", "BICGSTAB"};           // solvers only
  std::vector<std::string> preconditioners = {"jacobi", "sgs", "riluk", "muelu"};
};

std::vector<std::string> splitList(const std::string& list) {
  std::vector<std::string> out;
  std::string item;
  for (std::size_t p = 0; p <= list.size(); ++p) {
    if (p == list.size() || list[p] == ',') {
      if (!item.empty()) out.push_back(item);
      item.clear();
    } else {
      item += list[p];
    }
  }
  return out;
}

[[noreturn]] void usage(const std::string& message) {
  fmt::print(stderr,
             "fipsph_bench: {}\n"
             "usage: fipsph_bench stages|solvers [--case dam_break|drop_fip|drop_plain|bubbles_fip|bubbles_plain] [--sizes N1,N2,...]\n"
             "                    [--steps K|auto] [--warmup W] [--set key=value ...] [--csv FILE]\n"
             "                    [--methods CG,GMRES,BICGSTAB] [--preconditioners jacobi,sgs,riluk,muelu]\n",
             message);
  std::exit(2);
}

long parseCount(const std::string& text, const std::string& option) {
  try {
    std::size_t used = 0;
    double v = std::stod(text, &used);
    if (used < text.size() && (text[used] == 'k' || text[used] == 'K')) v *= 1e3, ++used;
    if (used < text.size() && (text[used] == 'm' || text[used] == 'M')) v *= 1e6, ++used;
    if (used != text.size() || !(v >= 1.0) || v > 1e8) throw std::invalid_argument("range");
    return static_cast<long>(v);
  } catch (const std::exception&) {
    usage(fmt::format("{} got '{}': allowed a count between 1 and 1e8 (10000, 40k, 1M)", option, text));
  }
}

Options parseOptions(int argc, char** argv) {
  if (argc < 2) usage("missing command");
  Options o;
  o.command = argv[1];
  if (o.command != "stages" && o.command != "solvers") usage(fmt::format("unknown command '{}': allowed stages, solvers", o.command));
  for (int a = 2; a < argc; ++a) {
    const std::string opt = argv[a];
    auto value = [&]() -> std::string {
      if (a + 1 >= argc) usage(opt + " needs a value");
      return argv[++a];
    };
    if (opt == "--case") {
      o.caseName = value();
      if (o.caseName != "dam_break" && o.caseName != "drop_fip" && o.caseName != "drop_plain" &&
          o.caseName != "bubbles_fip" && o.caseName != "bubbles_plain")
        usage(fmt::format("--case got '{}': allowed dam_break, drop_fip, drop_plain, bubbles_fip, bubbles_plain", o.caseName));
    } else if (opt == "--sizes") {
      o.sizes.clear();
      for (const auto& item : splitList(value())) o.sizes.push_back(parseCount(item, "--sizes"));
      if (o.sizes.empty()) usage("--sizes needs at least one count");
    } else if (opt == "--steps") {
      const std::string v = value();
      o.steps = v == "auto" ? 0 : static_cast<int>(parseCount(v, "--steps"));
    } else if (opt == "--warmup") {
      const std::string v = value();
      o.warmup = v == "0" ? 0 : static_cast<int>(parseCount(v, "--warmup"));
    } else if (opt == "--set") {
      o.overrides.push_back(value());
    } else if (opt == "--methods") {
      o.methods = splitList(value());
    } else if (opt == "--preconditioners") {
      o.preconditioners = splitList(value());
    } else if (opt == "--csv") {
      o.csv = value();
    } else {
      usage(fmt::format("unknown option '{}'", opt));
    }
  }
  return o;
}

// The case's scene at about n fluid particles.
Scene caseScene(const Options& o, long n) {
  const std::string dir = std::string(FIPSPH_SOURCE_DIR) + "/experiments/";
  std::vector<std::string> set;
  std::string file;
  if (o.caseName == "dam_break") {
    file = dir + "dam_break_large/scene.yaml";
    // d = 1/m m, so that the 4 m x 3 m tank is a whole number of spacings; 2 m^2 -> 2 m^2 fluid
    const double m = std::max(4.0, std::round(std::sqrt(static_cast<double>(n) / 2.0)));
    set.push_back(fmt::format("resolution={:.17g}", 1.0 / m));
  } else if (o.caseName.rfind("bubbles", 0) == 0) {
    file = dir + "rising_bubbles/scene.yaml";
    // d = 0.1/m m: the 0.8 m x 1.7 m tank and the 1.6 m fill are whole numbers of spacings
    const double m = std::max(2.0, std::round(std::sqrt(static_cast<double>(n) / 128.0)));
    const double d = 0.1 / m;
    set.push_back(fmt::format("resolution={:.17g}", d));
    set.push_back(fmt::format("domain.min=[{:.10g},{:.10g}]", -5 * d, -5 * d));
    set.push_back(fmt::format("domain.max=[{:.10g},{:.10g}]", 0.8 + 5 * d, 1.9));
    set.push_back(o.caseName == "bubbles_fip" ? "interface.model=fip" : "interface.model=plain_multiphase");
  } else {
    file = dir + "oscillating_drop/full.yaml";
    const double d = std::sqrt(std::numbers::pi / static_cast<double>(n));  // area pi R^2, R = 1 m
    set.push_back(fmt::format("resolution={:.10g}", d));
    set.push_back(fmt::format("lattice.origin=[{:.10g},{:.10g}]", d / 2, d / 2));
    set.push_back(o.caseName == "drop_fip" ? "interface.model=fip" : "interface.model=plain_multiphase");
  }
  set.push_back("output.every=0");
  for (const auto& s : o.overrides) set.push_back(s);
  return withTreatmentDefaults(loadScene(file, set));
}

// Under mpiexec with several ranks the stepper is decomposed over them (docs/parallel.md).
std::unique_ptr<IsphStepper> makeStepper(const Scene& scene) {
  std::unique_ptr<ParticleDomain> domain;
  if (DistributedDomain::launchedRanks() > 1) domain = std::make_unique<DistributedDomain>();
  return std::make_unique<IsphStepper>(scene, buildRunParts(scene), std::move(domain));
}

// over every rank's owned particles
// fluid particles this rank owns
long ownedFluid(const IsphStepper& s) {
  long n = 0;
  for (Index i = 0; i < s.ownedCount(); ++i) n += s.particles().kind[i] == Kind::Fluid;
  return n;
}

// fluid particles of every rank
long fluidCount(const IsphStepper& s) {
  const long n = ownedFluid(s);
  return s.domain() ? static_cast<long>(s.domain()->sum(static_cast<std::int64_t>(n))) : n;
}

bool printingRank(const IsphStepper& s) { return !s.domain() || s.domain()->rank() == 0; }

void stepOrThrow(IsphStepper& s) {
  const StepReport r = s.step();
  if (!r.finite || !r.solve.converged)
    throw std::runtime_error(fmt::format("step {} failed: {}", r.step, r.finite ? r.solve.message : "non-finite state"));
}

// Minor page faults of this process so far: a step that touches fresh memory (an allocation
// the hot path should not make) shows up here; first touch costs ~4 us per 4 KiB page on the
// EPYC host (docs/performance.md), ~11 us on the host of docs/solvers.md, "Matrix construction".
long minorFaults() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_minflt;
}

// ---- stages ---------------------------------------------------------------------------------
struct StageRow {
  long fluid = 0, total = 0;
  std::array<double, static_cast<int>(Stage::Count)> usPerParticleStep{};
  double usTotal = 0.0, secondsPerStep = 0.0, iterations = 0.0;
  double usWithoutOutput = 0.0;  // the whole step less the frame writing
  int steps = 0;
  // several ranks: the slowest rank's stage times; per step and rank, the largest
  int ranks = 1;
  double refreshesPerStep = 0.0, messagesPerStep = 0.0, megabytesPerStep = 0.0, redistributionsPerStep = 0.0;
  double migrationsPerStep = 0.0, repartitionsPerStep = 0.0;
  long ownedMax = 0, haloMax = 0;
  long fluidMin = 0, fluidMax = 0;  // owned fluid particles, smallest and largest rank
  double busyImbalance = 1.0;       // largest rank's time outside exchanges / the mean
  bool printing = true;
  double faultsPerStep = 0.0;  // page faults (fresh memory touched) per step, the largest rank's
};

// `steps` frames of the stepper's present state, as `fipsph run` writes them (several ranks:
// gathered on rank 0, which writes), timed as the output stage.
void writeFrames(IsphStepper& stepper, int steps, const std::string& frame) {
  GatheredState gathered;
  for (int k = 0; k < steps; ++k) {
    auto t = stepper.timer().scope(Stage::Output);
    const Particles* written = &stepper.particles();
    if (stepper.domain()) {
      gathered.gather(stepper);
      if (stepper.domain()->rank() != 0) continue;
      written = &gathered.particles;
    }
    const Particles& P = *written;
    io::VtuWriter vtu;
    vtu.setPoints(P.x, P.y);
    vtu.addVector("velocity", P.u, P.v);
    vtu.addScalar("pressure", std::span<const double>(P.p));
    vtu.addScalar("phase", std::span<const std::uint8_t>(P.phase));
    vtu.write(frame);
  }
  if (!stepper.domain() || stepper.domain()->rank() == 0) std::filesystem::remove(frame);
}

// The ranks' traffic and balance over the measured steps, into `row` (several ranks only).
void addRankTraffic(const IsphStepper& stepper, const ParticleDomain& d, const DomainTraffic& before, int steps,
                    double busy, StageRow& row) {
  row.ranks = d.ranks();
  const DomainTraffic after = d.traffic();
  row.refreshesPerStep = d.max(static_cast<double>(after.refreshes - before.refreshes)) / steps;
  row.messagesPerStep = d.max(static_cast<double>(after.messages - before.messages)) / steps;
  row.megabytesPerStep = d.max(8e-6 * static_cast<double>(after.valuesSent - before.valuesSent)) / steps;
  row.redistributionsPerStep = d.max(static_cast<double>(after.redistributions - before.redistributions)) / steps;
  row.migrationsPerStep = d.max(static_cast<double>(after.migrations - before.migrations)) / steps;
  row.repartitionsPerStep = d.max(static_cast<double>(after.repartitions - before.repartitions)) / steps;
  row.ownedMax = static_cast<long>(d.max(static_cast<double>(stepper.ownedCount())));
  row.haloMax = static_cast<long>(d.max(static_cast<double>(stepper.particles().size() - stepper.ownedCount())));
  const auto fluid = static_cast<double>(ownedFluid(stepper));
  row.fluidMax = static_cast<long>(d.max(fluid));
  row.fluidMin = static_cast<long>(-d.max(-fluid));
  row.busyImbalance = d.max(busy) / (d.sum(busy) / d.ranks());
  row.total = static_cast<long>(d.sum(static_cast<std::int64_t>(stepper.ownedCount())));
}

StageRow measureStages(const Options& o, long n) {
  const Scene scene = caseScene(o, n);
  auto stepper = makeStepper(scene);
  for (int k = 0; k < o.warmup; ++k) stepOrThrow(*stepper);
  // enough steps that a size's timing is not one disk hiccup or one scheduler slice
  const int steps = o.steps > 0 ? o.steps : std::clamp(static_cast<int>(2e6 / static_cast<double>(n)), 5, 200);
  const StageTimer before = stepper->timer();
  const std::string frame = (std::filesystem::temp_directory_path() / fmt::format("fipsph_bench_{}.vtu", n)).string();
  double iterations = 0.0;
  const DomainTraffic trafficBefore = stepper->domain() ? stepper->domain()->traffic() : DomainTraffic{};
  // the steps without output: on several ranks a frame write (rank 0) would make the other
  // ranks wait in their next exchange, and that wait would count as communication
  const long faultsBefore = minorFaults();
  const auto wallStart = std::chrono::steady_clock::now();
  for (int k = 0; k < steps; ++k) {
    const StepReport r = stepper->step();
    if (!r.finite || !r.solve.converged) throw std::runtime_error(fmt::format("step {} failed", r.step));
    iterations += r.solve.iterations;
  }
  double stepWall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
  double faults = static_cast<double>(minorFaults() - faultsBefore);
  // then as many frames of the last state: the output row, one frame per step
  writeFrames(*stepper, steps, frame);
  StageRow row;
  row.fluid = fluidCount(*stepper);
  row.total = stepper->particles().size();
  const double ps = static_cast<double>(row.fluid) * steps;
  row.steps = steps;
  // each stage's seconds on this rank; on several ranks the slowest rank's (each rank waits
  // for the slowest in every exchange, so the slowest rank's sum is the wall time)
  std::vector<double> seconds(static_cast<std::size_t>(Stage::Count));
  for (int s = 0; s < static_cast<int>(Stage::Count); ++s)
    seconds[static_cast<std::size_t>(s)] = stepper->timer().seconds(Stage(s)) - before.seconds(Stage(s));
  double total = 0.0, busy = 0.0;  // busy: outside exchanges and output
  for (int s = 0; s < static_cast<int>(Stage::Count); ++s) {
    total += seconds[static_cast<std::size_t>(s)];
    if (Stage(s) != Stage::Exchange && Stage(s) != Stage::Output) busy += seconds[static_cast<std::size_t>(s)];
  }
  if (const ParticleDomain* d = stepper->domain()) {
    faults = d->max(faults);
    for (double& sec : seconds) sec = d->max(sec);
    total = d->max(total);
    stepWall = d->max(stepWall);
    addRankTraffic(*stepper, *d, trafficBefore, steps, busy, row);
  }
  for (int s = 0; s < static_cast<int>(Stage::Count); ++s)
    row.usPerParticleStep[s] = 1e6 * seconds[static_cast<std::size_t>(s)] / ps;
  row.usTotal = 1e6 * total / ps;
  // the wall time of the steps (every stage, and what no stage timer covers)
  row.usWithoutOutput = 1e6 * stepWall / ps;
  row.printing = printingRank(*stepper);
  row.secondsPerStep = total / steps;
  row.faultsPerStep = faults / steps;
  row.iterations = iterations / steps;
  return row;
}

// Least-squares slope of log y against log x.
double fittedExponent(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = x.size();
  if (n < 2) return std::nan("");
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < n; ++i) mx += std::log(x[i]) / n, my += std::log(y[i]) / n;
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < n; ++i) {
    sxy += (std::log(x[i]) - mx) * (std::log(y[i]) - my);
    sxx += (std::log(x[i]) - mx) * (std::log(x[i]) - mx);
  }
  return sxy / sxx;
}

int runStages(const Options& o) {
  std::vector<StageRow> rows;
  const int ranks = DistributedDomain::launchedRanks();
  for (long n : o.sizes) {
    if (ranks == 1) fmt::print(stderr, "{}: N = {} ...\n", o.caseName, n);
    rows.push_back(measureStages(o, n));
  }
  if (!rows.empty() && !rows.front().printing) return 0;  // rank 0 reports
  fmt::print("case {}, {} warm-up steps, then timed steps, microseconds per fluid particle-step{}\n\n", o.caseName,
             o.warmup, ranks > 1 ? fmt::format(" (wall time, {} MPI ranks: each stage the slowest rank's)", ranks) : "");
  fmt::print("| stage |");
  for (const auto& r : rows) fmt::print(" N = {} |", r.fluid);
  fmt::print("\n|---|");
  for (std::size_t k = 0; k < rows.size(); ++k) fmt::print("---|");
  fmt::print("\n");
  for (int s = 0; s < static_cast<int>(Stage::Count); ++s) {
    fmt::print("| {} |", kStageNames[s]);
    for (const auto& r : rows) fmt::print(" {:.3f} |", r.usPerParticleStep[s]);
    fmt::print("\n");
  }
  fmt::print("| **whole step** |");
  for (const auto& r : rows) fmt::print(" **{:.3f}** |", r.usTotal);
  fmt::print("\n| whole step without output |");
  for (const auto& r : rows) fmt::print(" {:.3f} |", r.usWithoutOutput);
  fmt::print("\n| particle-steps / s |");
  for (const auto& r : rows) fmt::print(" {:.3g} |", 1e6 / r.usTotal);
  if (ranks > 1) {
    fmt::print("\n| owned / halo particles (largest rank) |");
    for (const auto& r : rows) fmt::print(" {} / {} |", r.ownedMax, r.haloMax);
    fmt::print("\n| owned fluid particles (smallest / largest rank) |");
    for (const auto& r : rows) fmt::print(" {} / {} |", r.fluidMin, r.fluidMax);
    fmt::print("\n| time outside exchanges and output, largest rank / mean |");
    for (const auto& r : rows) fmt::print(" {:.3f} |", r.busyImbalance);
    fmt::print("\n| halo refreshes / step |");
    for (const auto& r : rows) fmt::print(" {:.2f} |", r.refreshesPerStep);
    fmt::print("\n| redistributions / migrations / repartitions per step |");
    for (const auto& r : rows)
      fmt::print(" {:.3f} / {:.3f} / {:.3f} |", r.redistributionsPerStep, r.migrationsPerStep, r.repartitionsPerStep);
    fmt::print("\n| messages sent / step / rank |");
    for (const auto& r : rows) fmt::print(" {:.2f} |", r.messagesPerStep);
    fmt::print("\n| MB sent / step / rank |");
    for (const auto& r : rows) fmt::print(" {:.3f} |", r.megabytesPerStep);
  }
  fmt::print("\n| page faults / step{} |", ranks > 1 ? " / rank (largest)" : "");
  for (const auto& r : rows) fmt::print(" {:.0f} |", r.faultsPerStep);
  fmt::print("\n| timed steps |");
  for (const auto& r : rows) fmt::print(" {} |", r.steps);
  fmt::print("\n| PPE iterations / step |");
  for (const auto& r : rows) fmt::print(" {:.1f} |", r.iterations);
  std::vector<double> x, y;
  for (const auto& r : rows) x.push_back(static_cast<double>(r.fluid)), y.push_back(r.secondsPerStep);
  fmt::print("\n\nfitted exponent of seconds per step against N: {:.3f}\n", fittedExponent(x, y));
  if (!o.csv.empty()) {
    std::ofstream f(o.csv);
    f << "case,fluid_particles,particles";
    for (auto name : kStageNames) f << ",us_" << std::string(name);
    f << ",us_total,seconds_per_step,ppe_iterations,ranks,halo_refreshes_per_step,messages_per_step,megabytes_per_step\n";
    for (const auto& r : rows) {
      f << o.caseName << ',' << r.fluid << ',' << r.total;
      for (double v : r.usPerParticleStep) f << ',' << v;
      f << ',' << r.usTotal << ',' << r.secondsPerStep << ',' << r.iterations << ',' << r.ranks << ','
        << r.refreshesPerStep << ',' << r.messagesPerStep << ',' << r.megabytesPerStep << '\n';
    }
  }
  return 0;
}

// ---- solvers --------------------------------------------------------------------------------
int runSolvers(const Options& o) {
  std::ofstream csv;
  if (!o.csv.empty()) {
    csv.open(o.csv);
    csv << "case,unknowns,nonzeros,asymmetry,method,preconditioner,start,converged,iterations,setup_seconds,solve_seconds,residual\n";
  }
  for (long n : o.sizes) {
    const Scene scene = caseScene(o, n);
    auto stepper = makeStepper(scene);
    for (int k = 0; k < std::max(1, o.warmup); ++k) stepOrThrow(*stepper);
    const PressureSystem& A = stepper->lastSystem();
    // the step's own solution, to start from it as a warm start would (the next step's guess)
    const std::vector<double> previous = A.guess;
    const double asym = asymmetry(A);
    fmt::print("\n{}: {} unknowns ({} extra), {} nonzeros ({:.1f} per row), asymmetry {:.2e}\n", o.caseName, A.numRows,
               A.numExtraRows, A.nonZeros(), static_cast<double>(A.nonZeros()) / A.numRows, asym);
    fmt::print("| method | preconditioner | start | iterations | setup [s] | solve [s] | us / unknown | residual |\n");
    fmt::print("|---|---|---|---|---|---|---|---|\n");
    for (const std::string& m : o.methods) {
      for (const std::string& pc : o.preconditioners) {
        for (int warm = 0; warm < 2; ++warm) {
          SolverSpec spec = scene.solver;
          spec.method = m;
          spec.preconditioner = pc;
          spec.maxIterations = 5000;
          spec.onFailure = "error";
          auto solver = makePressureSolver(spec);
          std::vector<double> x = warm ? previous : std::vector<double>(A.numRows, 0.0);
          SolveStats st;
          try {
            st = solver->solve(A, x);
          } catch (const std::exception& e) {
            st.converged = false;
            st.message = e.what();
          }
          const double us = 1e6 * (st.setupSeconds + st.solveSeconds) / A.numRows;
          fmt::print("| {} | {} | {} | {} | {:.4f} | {:.4f} | {:.2f} | {} |\n", m, pc, warm ? "previous" : "zero",
                     st.converged ? fmt::format("{}", st.iterations) : fmt::format("not converged ({})", st.iterations),
                     st.setupSeconds, st.solveSeconds, us, fmt::format("{:.1e}", st.relativeResidual));
          if (csv)
            csv << o.caseName << ',' << A.numRows << ',' << A.nonZeros() << ',' << asym << ',' << m << ',' << pc << ','
                << (warm ? "previous" : "zero") << ',' << st.converged << ',' << st.iterations << ',' << st.setupSeconds
                << ',' << st.solveSeconds << ',' << st.relativeResidual << '\n';
        }
      }
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parseOptions(argc, argv);
  try {
    fipsph::keepFreedMemoryMapped();  // as the fipsph program does (core/memory_policy.hpp)
    return o.command == "stages" ? runStages(o) : runSolvers(o);
  } catch (const std::exception& e) {
    fmt::print(stderr, "fipsph_bench: {}\n", e.what());
    return 1;
  }
}
