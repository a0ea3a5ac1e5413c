// A scene as resolved from its file: every parameter with its unit, validated.
//
// The parser (scene_parser.hpp) fills this struct and rejects anything it cannot make sense
// of; everything downstream (particle generation, effects, the interface model, the solver)
// reads only this struct. Defaults here are the project's documented defaults; each field's
// key, unit, allowed range and doc are declared once in scene_schema.cpp (docs/scene-reference.md
// is generated from them).
#pragma once

#include <any>
#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <typeinfo>
#include <utility>
#include <vector>

// The numerics choices a scheme block names live with their numerics:
#include "core/body_force.hpp"           // WallPressureType
#include "core/gradient_correction.hpp"  // GradientType
#include "core/hs_source.hpp"            // SourceType
#include "core/kernel.hpp"               // KernelType
#include "core/laplacian.hpp"            // LaplacianType, LaplacianCorrection
#include "core/stabilisation.hpp"        // StabilisationType
#include "core/scene/expression.hpp"
#include "solvers/param_tree.hpp"
#include "solvers/pressure_solver.hpp"

namespace fipsph {

struct Point {
  double x = 0.0, y = 0.0;  // [m]
};

// A region of the plane: a rectangle, a circle, a union of regions, a difference (the first
// part minus all the others), or the points of a box where an expression in x, y is non-zero.
struct Region {
  enum class Shape { Rectangle, Circle, Union, Difference, Expression };
  Shape shape = Shape::Rectangle;
  Point min, max;        // rectangle corners, or the bounds of an expression region [m]
  Point center;          // circle centre [m]
  double radius = 0.0;   // circle radius [m]
  std::vector<Region> parts;
  // Expression region: inside where it is non-zero (true), within min <= x < max; its bounding
  // box cannot be derived from the text, so the scene gives it.
  Expression expression;

  // Throws ExpressionValueError where an expression region evaluates to NaN or an infinity.
  [[nodiscard]] bool contains(double x, double y) const;
  // Axis-aligned bounding box of the region [m].
  void bounds(Point& lo, Point& hi) const;
};

struct FluidSpec {
  std::string name;
  double density = 0.0;    // rho [kg/m^3], > 0
  double viscosity = 0.0;  // dynamic viscosity mu [Pa s], >= 0 (used only with the viscosity effect)
  Region region;
};

struct InitialVelocitySpec {
  enum class Type { Zero, Uniform, Strain, Expression };
  Type type = Type::Zero;
  Point value;         // uniform velocity [m/s]
  double rate = 0.0;   // strain rate A0 [1/s]: u = A0 (x - cx), v = -A0 (y - cy)
  Point center;        // strain centre [m]
  Expression u, v;     // expression: the velocity [m/s] in x, y [m], at each fluid particle
};

// A rectangular tank: wall particles in `layers` rows outside the inner faces min..max on the
// listed sides. The first row (at d/2 outside the face) is the PPE wall layer; the rows behind
// it are dummy particles.
struct WallSpec {
  Point min, max;  // inner faces of the tank [m]
  bool left = true, right = true, bottom = true, top = false;
  int layers = 0;  // 0 = ceil(r_s / d), enough to fill the kernel support
  // free-slip sides (a subset of the sides): no shear stress there; the others are no-slip
  bool slipLeft = false, slipRight = false, slipBottom = false, slipTop = false;
  [[nodiscard]] bool anySlip() const { return slipLeft || slipRight || slipBottom || slipTop; }
};

struct GravitySpec {
  Point g{0.0, -9.81};  // [m/s^2]
};
struct CentralForceSpec {
  double omega = 1.0;  // Omega [1/s]: f = -Omega^2 (x - c)
  Point center;        // c [m]
};
// laminar viscosity, Morris form, from each fluid's mu
struct ViscositySpec {
  // Which neighbours a particle's viscous sum runs over: its own phase only, or every fluid.
  // Auto is resolved by the interface treatment when a run is set up (withTreatmentDefaults,
  // strategies/registry.hpp): across for the three built-in treatments (docs/method.md
  // section 11); within leaves the interface without shear stress.
  enum class Phases { Auto, Within, Across };
  Phases phases = Phases::Auto;
};

// surface tension between the scene's two fluids (docs/method.md section 18)
struct SurfaceTensionSpec {
  double sigma = 0.0;  // surface tension coefficient [N/m]
  // force: a continuum surface force in the momentum equation; jump: the Laplace jump
  // sigma kappa across every cross-phase link of the PPE and of the pressure gradient
  enum class Form { Force, Jump };
  Form form = Form::Force;
  // how many times the curvature is averaged over the band (weights |grad c| W)
  int curvaturePasses = 1;
};

namespace scene_detail {
// The key of the effect registered with the spec struct `spec` (scene_schema.hpp's
// declareEffect; the built-in four are registered there), or "" when none is.
std::string_view effectKeyOf(const std::type_info& spec);
}  // namespace scene_detail

// The effects a scene names; an absent effect is never built, computed or allocated. Every
// effect is registered (core/effects/effect_registry.hpp; the built-in four too), and the scene
// holds each one it names as its key and its spec struct, read by type:
//   if (const GravitySpec* g = scene.effects.find<GravitySpec>()) ...
struct EffectsSpec {
  struct Registered {
    std::string key;
    std::any spec;
  };
  std::vector<Registered> registered;  // as parsed: in the order the effects were registered

  // The spec of the effect registered with this spec struct, or nullptr when the scene does
  // not name it.
  template <class Spec>
  [[nodiscard]] const Spec* find() const {
    for (const Registered& r : registered)
      if (const Spec* s = std::any_cast<Spec>(&r.spec)) return s;
    return nullptr;
  }
  template <class Spec>
  [[nodiscard]] Spec* find() {
    return const_cast<Spec*>(std::as_const(*this).find<Spec>());
  }
  // The spec of the effect `key`, or nullptr when the scene does not name it.
  template <class Spec>
  [[nodiscard]] const Spec* find(std::string_view key) const {
    for (const Registered& r : registered)
      if (r.key == key) return std::any_cast<Spec>(&r.spec);
    return nullptr;
  }
  // Names the effect registered with this spec struct (replacing the spec the scene has for
  // it). Throws std::logic_error for a spec struct that no effect is registered with.
  template <class Spec>
  Spec& set(Spec spec) {
    if (Spec* s = find<Spec>()) return *s = std::move(spec);
    const std::string_view key = scene_detail::effectKeyOf(typeid(Spec));
    if (key.empty()) throw std::logic_error("EffectsSpec::set: no effect is registered with this spec struct");
    return *std::any_cast<Spec>(&registered.emplace_back(Registered{std::string(key), std::move(spec)}).spec);
  }
  // Leaves out the effect registered with this spec struct.
  template <class Spec>
  void erase() {
    std::erase_if(registered, [](const Registered& r) { return r.spec.type() == typeid(Spec); });
  }
};

// The shared ISPH discretisation (docs/method.md section 1). Defaults: docs/method.md.
// How the PPE is built (docs/method.md section 17): compact, the treatment's own rows (a
// Laplacian over one support); exact, G^T (V/rho) G from the treatment's pressure gradient G
// (two supports), the projection that can never add kinetic energy.
enum class PpeType { Compact, Exact };

struct SchemeSpec {
  KernelType kernel = KernelType::WendlandC2;
  double hOverD = 1.2;                   // h / d [-]
  LaplacianType laplacian = LaplacianType::Morris;
  GradientType gradient = GradientType::CorrectedDifference;
  double correctionMinDet = 0.1;         // det of the moment matrix below which L = identity [-]
  SourceType source = SourceType::HS;
  PpeType ppe = PpeType::Compact;
  bool ecs = false;                      // error-compensating source (Khayyer & Gotoh 2011), with HS
  double densityInvariance = 0.0;        // gamma of the relaxed density-invariance source
                                         // gamma (n* - n0)/(n0 dt^2) (Asai et al. 2012); 0 = off [-]
  StabilisationType stabilisation = StabilisationType::DS;
  double stabilisationDistance = 0.9;    // d_DS / d [-]; default d (1 - alpha_dt)
  // Bounded DS (docs/method.md section 9): beyond undoing a pair's approach in the step, at
  // most this separation per pair and step / d_DS; 0 = unbounded (the published DS) [-]
  double stabilisationCap = 0.05;
  // false: the cap is per time step; true: per Courant step alpha_dt d / max|u|, and a
  // shorter step gets its share dt / (alpha_dt d / max|u|), so the separation per unit time
  // does not grow as dt shrinks (a capillary or viscous time step)
  bool stabilisationCapPerCourantStep = false;
  // A particle with fewer fluid neighbours of its own phase than this shares the DS of its
  // pairs across phases by volume, not by mass; 0 = off (by mass always)
  int stabilisationIsolated = 3;
  bool shifting = false;                 // Fickian particle shifting (core/particle_shifting.hpp)
  double shiftingCoefficient = 2.0;      // A in dr = -A h |u| dt grad C [-]
  double shiftingMax = 0.1;              // cap on the shift per step / d [-]
  // the outward normal part of the shift is dropped on the free surface, and also next to it
  bool shiftingNearSurface = true;
  double freeSurfaceBeta = 0.97;         // free surface where n < beta n0 ... [-]
  double freeSurfaceOffset = 0.15;       // ... and the neighbour centroid is off by more than this times d [-]
  double freeSurfaceBetaLow = 0.75;      // ... or n < beta_low n0 alone [-]
  // Where p = 0 on a free surface: at the surface particles (centre) or half a spacing outside
  // them (half_spacing, where the fluid they represent ends).
  enum class ZeroLevel { Centre, HalfSpacing } freeSurfaceZeroLevel = ZeroLevel::Centre;
  double freeSurfaceLambda = 0.55;       // ... or lambda_min(M) < this times the lattice value (0 = off) [-]
  // which particles the eigenvalue test applies to: every one, or those whose support holds
  // one fluid phase only
  enum class LambdaSupports { All, SinglePhase } freeSurfaceLambdaSupports = LambdaSupports::All;
  WallPressureType wallPressure = WallPressureType::Hydrostatic;
  LaplacianCorrection laplacianCorrection = LaplacianCorrection::Consistent;
  int reorderEvery = 50;                 // reorder particles by cell every k neighbour rebuilds (0 = never)
};

struct InterfaceSpec {
  std::string model = "single_phase";  // a registered treatment (strategies/registry.cpp)
  ParamList options;                   // model-specific, validated by the model
  std::string modelWhere;              // where `model` was written ("file:line:col", "--set ..."), for messages
};

struct TimeSpec {
  double end = 1.0;          // simulated end time [s], > 0
  double courant = 0.1;      // alpha_dt [-], 0 < alpha_dt <= 0.5
  double dtMax = std::numeric_limits<double>::infinity();  // [s]
  double dtMin = 1e-9;       // a step below this is a dt collapse and stops the run [s]
  std::int64_t maxSteps = std::numeric_limits<std::int64_t>::max();
  // dt <= c sqrt(h / max|a_p|), a_p = -(1/rho) grad p of the last step; 0 = off [-]
  double pressureAccelerationLimit = 0.0;
  // A step whose largest particle displacement exceeds this times d is rejected and retaken
  // with a smaller dt; 0 = off [-]
  double maxStepDisplacement = 0.0;
};

// Closed domains (no free surface): the PPE fixes pressure only up to a constant; the gauge
// fixes it. `point`: the fluid particle nearest to `point` has `pressure`; `mean`: the
// volume-weighted mean fluid pressure is `pressure`.
struct GaugeSpec {
  enum class Type { Point, Mean };
  Type type = Type::Point;
  std::optional<Point> point;  // [m]; default: the top centre of the fluid's bounding box
  double pressure = 0.0;       // [Pa]
};

struct OutputSpec {
  double every = 0.05;       // simulated time between frames [s]; 0 = first and last only
  bool vtu = true;           // write VTU frames + the .pvd series
  double progressSeconds = 2.0;  // wall time between progress lines [s]; 0 = none
  // Checkpoints (docs/output.md): every checkpointEvery of simulated time and every
  // checkpointWallSeconds of wall time, whichever comes first (0 = that trigger off); a run
  // also writes one when it ends or is interrupted.
  double checkpointEvery = 0.0;           // [s]
  double checkpointWallSeconds = 600.0;   // [s]
};

// What the run compares itself with (every run reports an error against a reference).
struct ReferenceSpec {
  std::string type = "none";  // a registered reference (app/references/reference.cpp)
  std::string typeWhere;      // where `type` was written ("file:line:col", "--set ..."), for messages
  double columnWidth = 0.0;   // martin_moyce: a [m]
  std::string phase;          // the fluid measured (the drop, the liquid); "" = the densest
  Point probe;                // optional pressure probe [m]
  bool hasProbe = false;
  // published target values a reference reports its errors against (rising_bubble)
  enum class Benchmark { None, Hysing1 };
  Benchmark benchmark = Benchmark::None;
};

// Limits beyond which a run is declared broken (docs/output.md).
struct GuardSpec {
  double maxVolumeError = 0.5;  // max |n/n0 - 1| over non-surface fluid particles [-]
  std::int64_t maxScattered = std::numeric_limits<std::int64_t>::max();
  // (E - E0) / |E0| above which the run is broken: no scene has an energy source that could
  // multiply its energy elevenfold, a blow-up does (and then crawls on with a shrinking dt)
  double maxEnergyGrowth = 10.0;
};

struct Scene {
  std::string name;          // used for output file names
  std::string description;
  std::string sourceFile;    // where it came from ("<built-in>" for the default scene)
  double d = 0.0;            // particle spacing [m], > 0
  Point domainMin, domainMax;  // a particle outside this box breaks the run [m]
  Point latticeOrigin;       // one lattice point [m]; default (d/2, d/2) from the tank corner
  // psi [m^2]: each fluid lattice point is carried for unit pseudo-time along (dpsi/dy, -dpsi/dx)
  // before its fluid is decided (core/scene/stream_function_map.hpp); empty: the plain lattice
  Expression latticeStreamFunction;
  std::vector<FluidSpec> fluids;
  std::vector<WallSpec> walls;
  InitialVelocitySpec initialVelocity;
  EffectsSpec effects;
  SchemeSpec scheme;
  InterfaceSpec interface;
  SolverSpec solver;
  TimeSpec time;
  GaugeSpec gauge;
  OutputSpec output;
  ReferenceSpec reference;
  GuardSpec guard;
};

}  // namespace fipsph
