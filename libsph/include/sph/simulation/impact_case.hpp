#pragma once
/// @file Drop impacts on a dry or a wetted wall, from physical inputs (issue 4).
///
/// An ImpactSpec holds what an experimentalist would state (D, U, the liquid, the wall's
/// contact angle, the film thickness, the resolution D/Δx and the run length in t* = tU/D0);
/// buildImpactCase() turns it into a CaseConfig the Simulation runs, the outcome geometry the
/// diagnostics need, and the numbers a table reports (effective D0, groups, particle counts).
/// Every rule it applies (gap, contact time, domain size, sound speed) is documented on the
/// fields of ImpactCase and in docs/input_format.md ("Impact cases").
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "sph/core/types.hpp"
#include "sph/diagnostics/impact_outcome.hpp"
#include "sph/simulation/case_config.hpp"
#include "sph/simulation/simulation.hpp"

namespace sph {

/// A liquid's properties [SI].
struct Liquid {
  std::string name = "water";
  Real density = 998.0;         ///< ρ [kg/m³]
  Real viscosity = 1.0e-3;      ///< μ [Pa s]
  Real surfaceTension = 0.0728; ///< σ [N/m]; 0 = no surface-tension force
};

/// One impact, in physical inputs. Defaults are the only defaults of the "impact" block of
/// batch files (docs/input_format.md).
struct ImpactSpec {
  std::string name = "impact";
  Dimension dimension = Dimension::Three;
  Real diameter = 2.0e-3;      ///< nominal drop diameter D [m] (the lattice sphere/disc radius is D/2)
  Real speed = 1.0;            ///< drop speed |u| at release [m/s]
  Real impactAngle = 0.0;      ///< angle of the velocity from the wall normal [rad], in [0, π/2)
  Liquid liquid;
  Real contactAngle = kPi / 2; ///< static contact angle θ on the wall [rad] (used when σ > 0)
  Real filmThickness = 0.0;    ///< film thickness h_f [m]; 0 = dry wall
  Real resolution = 20.0;      ///< D/Δx [-]
  Real endTimeStar = 3.0;      ///< run length after contact, t*_end = t U/D0 [-]
  Real outputIntervalStar = 0.05;  ///< outcome frame interval in t* [-]
  Real gapRatio = 2.0;         ///< gap/Δx between the drop's lowest particle and contact [-]
  Real soundSpeedFactor = 10.0; ///< c0 ≥ this × |u| [-]
  bool gravity = true;         ///< gravity 9.81 m/s² towards the wall
  /// Simulate only the part of the flow on one side of its mirror planes through the impact
  /// axis (boundary/symmetry_planes.hpp): a quarter in 3-D (half for an oblique impact, whose
  /// plane of symmetry contains the velocity), a half in 2-D (normal impacts only). Outcomes
  /// are computed on the unfolded whole flow. JSON "symmetry": "full" (false) or "mirror".
  bool mirrorSymmetry = false;
  /// Numerics other than Δx (which follows from the resolution): kernel, h/Δx, wall
  /// treatment, CFL, density diffusion, surface-tension range. Defaults: CaseConfig's, except
  /// density diffusion "molteni-colagrossi-2009" with δ = 0.1 (impact pressure noise).
  NumericsConfig numerics = defaultImpactNumerics();

  static NumericsConfig defaultImpactNumerics() {
    NumericsConfig n;
    n.densityDiffusion.model = "molteni-colagrossi-2009";
    n.densityDiffusion.delta = 0.1;
    return n;
  }
};

/// The dimensionless groups of an impact (outcomes.md; the same formulas as
/// libimpactmodel's computeGroups): We = ρU²D0/σ, Re = ρUD0/μ, Oh = μ/√(ρσD0),
/// K = We Oh^−0.4 (Cossali et al. 1997), δ = h_f/D0, U the wall-normal speed.
/// We, Oh and K are infinite when σ = 0.
struct ImpactGroups {
  Real we = 0.0;
  Real re = 0.0;
  Real oh = 0.0;
  Real k = 0.0;
  Real delta = 0.0;
};
ImpactGroups impactGroups(Real d0, Real normalSpeed, const Liquid& liquid, Real filmThickness);

/// Liquids known by name (validation.md §3–4): "water" (998 kg/m³, 1.0e-3 Pa s, 0.0728 N/m),
/// "glycerol-50" (1126, 6e-3, 0.068) and "glycerol-85" (1220, 0.109, 0.066).
const std::vector<Liquid>& namedLiquids();
/// The named liquid, or nullptr.
const Liquid* findLiquid(const std::string& name);

/// Maximum spread factor of Laan et al., Phys. Rev. Applied 2, 044018 (2014), eq. (4):
/// β_max Re^−1/5 = P^½/(A + P^½), P = We Re^−2/5, A = 1.24 (validation.md §3).
Real laanMaxSpread(Real we, Real re);
/// Crown radius prefactor of Yarin & Weiss, J. Fluid Mech. 283, 141 (1995):
/// R/D = (2/(3δ))^¼ (t* − t0*)^½ (validation.md §4).
Real yarinWeissCoefficient(Real delta);
/// Splash threshold of Cossali, Coghe & Marengo, Exp. Fluids 22, 463 (1997):
/// K_c = 2100 + 5880 δ^1.44 (0.1 < δ < 1).
Real cossaliSplashThreshold(Real delta);

/// One impact ready to run.
struct ImpactCase {
  ImpactSpec spec;
  /// The case the Simulation runs. Simulated time starts at 0 with the drop a gap above
  /// contact and ends at contactTime + t*_end D0/U.
  CaseConfig config;
  /// Outcome geometry: Δx, effective D0, wall-normal U, effective h_f, wall surface at 0, the
  /// impact axis through the origin.
  diagnostics::ImpactGeometry geometry;
  diagnostics::OutcomeSettings settings;
  /// Origin of each geometry block's liquid (block 0 = drop, block 1 = film), sized to cover
  /// the wall blocks too, for diagnostics::originsFromBlocks().
  std::vector<diagnostics::LiquidOrigin> originByBlock;
  Real spacing = 0.0;            ///< Δx = D/resolution [m]
  Real effectiveDiameter = 0.0;  ///< D0 from the drop's particle volume N Δx^dim [m]
  Real normalSpeed = 0.0;        ///< U = |u| cos α [m/s]
  Real tangentialSpeed = 0.0;    ///< U_t = |u| sin α [m/s]
  Real filmThickness = 0.0;      ///< effective h_f = film layers × Δx [m]
  int filmLayers = 0;
  /// Height of the contact surface: the wall surface (0) or the film surface (h_f) [m].
  Real contactSurface = 0.0;
  Real gap = 0.0;                ///< gapRatio × Δx [m]
  /// Simulated time at which the drop's lowest particle reaches one Δx above the top layer
  /// of the wall or film particles (where a resting layer would sit), falling the gap at U
  /// under gravity: gap = U t + ½ g t². Outcome time t = simulated time − contactTime [s].
  Real contactTime = 0.0;
  Real soundSpeed = 0.0;         ///< c0 = max(soundSpeedFactor |u|, 1.02 c_coh) [m/s]
  Real cohesionSoundSpeed = 0.0; ///< minimumSoundSpeedForCohesion() of the case [m/s]
  Real halfWidth = 0.0;          ///< lateral half-width W of the whole flow's periodic domain [m]
  /// With mirror symmetry: the lateral axes with mirror planes (at 0 and W, owned region
  /// [0, W]); empty for a full-domain run.
  std::vector<int> mirrorAxes;
  Real outputInterval = 0.0;     ///< outcome frame interval [s]
  ImpactGroups groups;
  std::size_t dropParticles = 0;           ///< of the whole drop
  std::size_t simulatedDropParticles = 0;  ///< of the simulated part (= dropParticles without mirror planes)
  std::size_t filmParticles = 0;
  std::size_t wallParticles = 0;
};

/// Builds the case. Rules:
/// - Δx = D/resolution; the drop is the lattice sphere (3-D) or disc (2-D) of radius D/2,
///   D0 = equivalentDiameter(N Δx^dim).
/// - Dry wall: a wall slab below z = 0 (vertical axis z in 3-D, y in 2-D) as thick as
///   wallThickness(). Wet wall: a film of round(h_f/Δx) layers (≥ 1) on it, at rest.
/// - Mirror symmetry: on each mirrored lateral axis the owned region is [0, W] between two
///   mirror planes (a mirror at both ends is the periodic continuation of the full domain
///   [−W, W]), the domain reaches symmetryGhostMargin() past each plane for the ghosts, and
///   the wall slab reaches interactionRadius() past each plane (the walls real fluid sees).
/// - Lateral axes periodic, half-width W = D0 (1 + 1.5 r), r = the largest expected radius
///   of wetted liquid in D0: max(β_Laan/2, Yarin–Weiss R/D0 at t*_end on a film, 1), rounded
///   up to whole Δx; the domain top leaves 2 U t_end + D0 above the drop's top.
/// - With surface tension a film must hold at least range_ratio (5) whole layers: thinner, it
///   is never bulk liquid and does not stay at rest (filmAtRest(), docs/validation.md "Thin
///   films at rest"); refused with "/film_thickness" naming the thickness and the resolution
///   that would do.
/// @throws ConfigError naming the field ("/resolution", "/film_thickness", ...) when inputs
///   are out of range or inconsistent.
ImpactCase buildImpactCase(const ImpactSpec& spec);

/// The film of a wet impact alone, at rest: buildImpactCase(spec)'s case without the drop, on
/// a periodic patch of 2 halfCells Δx along each lateral axis (no mirror planes), run for
/// `endTime` [s] with outputs every `outputInterval` [s]. Every numeric of the impact is kept
/// (Δx, c0, the wall's λ, the pair-force range, density diffusion, wall treatment, gravity),
/// so a film that does not stay at rest here would not stay at rest under the drop either
/// (docs/validation.md, "Thin films at rest"). Films thinner than the pair force's range are
/// built too (buildImpactCase() refuses them): this case is how that limit was measured.
/// @throws ConfigError as buildImpactCase() otherwise, and "/film_thickness" for a dry spec.
CaseConfig filmAtRest(const ImpactSpec& spec, int halfCells, Real endTime, Real outputInterval);

/// Checks every field's range. @throws ConfigError "/<field>: must be ..., got ...".
void validate(const ImpactSpec& spec);

/// Called at every outcome frame (simulation state and the frame just added).
using ImpactFrameCallback = std::function<void(const Simulation&, const diagnostics::FrameOutcome&)>;

/// Runs an impact: frames at simulated time 0 and then at contactTime + k Δt_out (k ≥ 0)
/// until the end; each is fed to `outcome` with the outcome time t − contactTime.
/// `resume`, when given, is the state of this run at one of its frames (a checkpoint's owned
/// particles, time and step) and `outcome` the accumulator as it was after that frame: the run
/// goes on from there with the next frame, and ends as the uninterrupted run (bit for bit; to
/// round-off with mirror planes, whose ghosts are rebuilt at the restart).
/// @returns the number of steps taken (counted from the start of the run).
/// @throws ConfigError (the case cannot be built) or NumericalError (it diverged); the
///   frames before the failure stay in `outcome`.
long runImpact(const ImpactCase& impact, diagnostics::ImpactOutcomeAccumulator& outcome,
               const ImpactFrameCallback& onFrame = {}, std::optional<InitialState> resume = std::nullopt);

}  // namespace sph
