/*---------------------------------------------------------------------------*\
Class
    Foam::viscosityModels::ChialvoSunSundaresan

Description
    Granular rheology of Chialvo, Sun & Sundaresan (PRE 85, 021305, 2012) as
    a generalised-Newtonian viscosity: sigma = p (I - eta S_hat) gives

        nu = eta(I, gammaHat) p / (rho gammaDot),   gammaDot = 2|D|,

    with I = gammaDot d/sqrt(p/rhoS) and gammaHat = gammaDot d/sqrt(k/(rhoS d)),
    evaluated per cell and boundary face every time the solver corrects its
    viscosity. p is the solver's pressure field (dynamic [Pa] or kinematic
    [m2/s2], recognised from its dimensions), looked up when first needed
    (interFoam builds its mixture before p exists: nu = nuMin until then).
    Every number comes from the constitutive core (src/granularRheology).
    For any incompressible solver with a singlePhaseTransportModel
    (simpleFoam, pimpleFoam, nonNewtonianIcoFoam) or a phase of interFoam.

    The law is regularised where it has no finite viscosity: gammaDot is
    taken as at least gammaDotMin, p as at least max(pMin, 0), and nu is
    clipped to [nuMin, nuMax] (capForm hard) or joined to nuMax in series
    (capForm harmonic): static zones get nuMax, regions without contact
    pressure (free surfaces, air) nuMin. Below I_cap(p) the capped material
    is a Newtonian fluid of viscosity nuMax, so a static zone creeps at
    gammaDot = tau/(rho nuMax); nuMax must be far above the flowing law's
    viscosity, nuMax >> etaS p L/(2 rho U) for a zone of size L next to a
    flow of speed U.

    At start-up the model prints the constants it uses, the range of I where
    the paper's law is well posed, the well-posed form's joint, and I_cap(p)
    for p = 1 Pa ... 100 kPa. It prints one line "ChialvoSunSundaresan:
    warning: ..." for each solver set-up that the stability matrix measured
    to fail (below) when the warning starts to apply: at the first time
    step, or later when fvSolution, fvOptions or controlDict change (re-read
    with runTimeModifiable yes); after its own entries are re-read, every
    warning that applies is printed again.

Usage
    In system/controlDict:
    \verbatim
    libs ("libgranularRheologyFoam.so");
    \endverbatim
    In constant/transportProperties, or in the granular phase's dictionary
    of interFoam, the minimal set-up (glass beads; the recommended one):
    \verbatim
    transportModel  ChialvoSunSundaresan;

    ChialvoSunSundaresanCoeffs
    {
        d       1e-3;   // particle diameter [m]
        rhoS    2500;   // solid density [kg/m3]
        k       7e7;    // contact stiffness k_n [N/m]
        rho     1500;   // bulk density [kg/m3] (interFoam: the phase's rho if absent)
        mu      0.5;    // friction: phiC, etaS, alphaQS of the paper's Tables I, II
        nuMax   10;     // viscosity cap [m2/s]
    }
    \endverbatim
    A fitted set replaces mu: #include "granularRheologyCoeffs" (granularFit).

    Where the entries comprise (each may carry dimensions, d [0 1 0 0 0 0 0]
    1e-3; a missing required entry, a value outside its range or an entry
    not in this table stops the solver with an error naming it):
    \table
        Property       | Description                              | Required | Default value | Range
        d              | particle diameter [m]                    | yes      |               | (0, inf)
        rhoS           | solid density [kg/m3]                    | yes      |               | (0, inf)
        k              | normal contact stiffness [N/m]           | yes      |               | (0, inf)
        rho            | bulk density [kg/m3]                     | single-phase solvers | interFoam: the phase's rho | (0, inf)
        mu             | friction coefficient: phiC, etaS, alphaQS of Tables I, II | mu or phiC, etaS, alphaQS | | [0, 1]
        phiC           | critical solid fraction                  | see mu   | from mu       | (0, 0.7405]
        etaS           | yield stress ratio                       | see mu   | from mu       | [0, inf)
        alphaQS        | quasi-static pressure coefficient        | see mu   | from mu       | (0, inf)
        alphaInert     | inertial pressure coefficient            | no       | 0.021         | (0, inf)
        alphaInt       | intermediate pressure coefficient        | no       | 0.099         | (0, inf)
        I0             | eta_hard: inertial number scale          | no       | 0.32          | (0, inf)
        alpha1         | eta_hard: rise above etaS                | no       | 0.37          | [0, inf)
        beta1          | eta_hard: exponent                       | no       | 1.5           | (0, inf)
        gammaHat0      | eta_soft: shear-rate scale               | no       | 0.1           | (0, inf)
        alpha2         | eta_soft: coefficient (0: hard particles) | no      | 0.2           | [0, inf)
        beta2          | eta_soft: exponent                       | no       | 1             | (0, inf)
        exponentQS     | pressure law: quasi-static exponent      | no       | 0.6666667     | (0, inf)
        exponentInt    | pressure law: intermediate exponent      | no       | 0.5           | (0, inf)
        exponentInert  | pressure law: inertial exponent          | no       | 2             | (0, inf)
        blendExponent  | n: pHat = (pQS^n + pInt^n)^(1/n) above phiC (fit extension) | no | 1 | (0, inf)
        denseBlend     | w of the dense inertial blend above phiC (fit extension) | no | 0 | [0, 1]
        alphaDense     | pDense = alphaDense gammaHat^2 of that blend | no   | 0             | [0, inf)
        softness       | off: eta = eta_hard(I) (alpha2 = 0)      | no       | on            | on, off
        regularisation | wellPosed: Barker & Gray below I_N; paper: as published | no | wellPosed | wellPosed, paper
        p              | pressure field, [Pa] or [m2/s2]          | no       | p             | a volScalarField
        nuMax          | viscosity cap [m2/s]                     | yes      |               | (nuMin, inf)
        nuMin          | viscosity floor [m2/s] (where p <= 0)    | no       | 0             | [0, inf)
        gammaDotMin    | shear-rate floor [1/s]                   | no       | 1e-6          | (0, inf)
        pressureRelaxation | w: the law sees p_law + w (p - p_law), once per time step | no | 0.2 | (0, 1]
        capForm        | hard: min(nu_law, nuMax); harmonic: 1/(1/nu_law + 1/nuMax) | no | hard | hard, harmonic
        pMin           | floor of the pressure the law sees [Pa]  | no       | 0             | [0, inf)
        normalStressRatio | r: the law at p_mean = p/r            | no       | 1             | (0.5, 2]
        writeFields    | write I, gammaHat, eta, solidFraction, regime (and xi with nonLocal) | no | off | on, off
        nonLocal       | the non-local fluidity option (sub-dictionary, below) | no | absent: the local law | a sub-dictionary
    \endtable
    (etaS = 0 with regularisation wellPosed is refused as well: its hard law
    has no well-posed joint; denseBlend > 0 needs blendExponent 1.)

    When to change an entry from its default:
    - mu or the constants: for another material; a fitted dictionary from
      granularFit sets all of them, including exponent*, blendExponent,
      denseBlend and alphaDense (extensions that only a fit should set).
    - rho: always for single-phase solvers (required there).
    - softness off: for stiff grains (gammaHat <= 1e-6, as glass beads) it
      changes no tutorial's answer beyond its last digit and saves 17 % of
      the model's own cost; keep it on for soft grains (gammaHat >~ 1e-3).
    - regularisation paper: only to compare with the law as published; it
      is ill posed below I ~ 0.03 (perturbations grow the faster the finer
      the mesh) and has first-order errors at its yield surface.
    - nuMax: 10 m2/s in every tutorial; lower only while I_cap(p) (printed)
      stays far below the flow's I; a larger cap costs more pressure
      correctors with the predictor on (diffusionCorrectors sets them
      ~ nuMax^0.6).
    - nuMin, gammaDotMin: rarely; nuMin > 0 makes the unloaded material
      (p <= 0) viscous.
    - pressureRelaxation: 0.2 keeps the nu-p feedback from running away
      where nu is large (the chute from rest with the predictor on and
      without fluxVelocity: 95 % off with 1, 0.16 % with 0.2; with
      fluxVelocity both pass, 0.17 %); 1 with capForm harmonic for a
      deposit at a large cap, where 0.2 lets its start burst (below).
    - capForm harmonic, pMin 1, pressureRelaxation 1 (with fluxVelocity,
      p_rgh relTol 0, predictor on): a collapse or deposit that must stop
      at caps of 1 to 1e2 m2/s; the harmonic cap is below the law by
      nu_law/nuMax where it flows, so keep hard elsewhere.
    - normalStressRatio: r = sigma_zz/p_mean of the DEM (about 1.05) when
      the continuum's p should be read as the normal stress across the
      shear (a chute's momentum balance fixes tau/sigma_zz).
    - writeFields on: to look at the law's state (costs 2.4 times the
      viscosity update); the fields are named <field>.<nu name>.

    The non-local option (granular fluidity; Kamrin & Koval 2012, dynamic
    form of Kamrin & Henann 2015; the equations and their derivation in
    src/granularRheology/nonLocalFluidity.hpp). Off unless the
    sub-dictionary is there:
    \verbatim
    ChialvoSunSundaresanCoeffs
    {
        ...
        nonLocal
        {
            amplitude   0.5;    // A: diffusion coefficient A^2 d^2 of the fluidity
            timeScale   5e-3;   // t0 [s]: how fast g relaxes (not where to)
            baseLength  0;      // l_b/d of the mixed (Robin) patches of the fluidity
            restingAmplitude 0; // A_rest: the amplitude at rest (0: A everywhere)
            amplitudeInertialNumber 1e-3; // I_A: the fluidity's I over which A_rest fades to A
            // amplitudeStress 0.025; // sigma_A [Pa]: fade by I_g p/sigma_A instead (a local Froude number)
            initialFluidity local; // local: from the local model's viscosity; read: the field file's values
        }
    }
    \endverbatim
    \table
        Property       | Description                              | Required | Default value | Range
        amplitude      | non-local amplitude A (0: the local law's steady states) | yes | | [0, 10]
        timeScale      | t0 of the fluidity equation [s]          | yes      |               | (0, inf)
        baseLength     | l_b/d: g = l_b dg/dn on the fluidity's mixed patches | no | 0 | [0, inf)
        restingAmplitude | A_rest, 0 (off) or at least amplitude: D = d^2 (A^2 + (A_rest^2 - A^2) exp(-I_g/I_A)), I_g = mu g d sqrt(rhoS/p) | no | 0 | [0, 10]
        amplitudeInertialNumber | I_A of restingAmplitude | no | 1 | (0, 1]
        amplitudeStress | sigma_A [Pa] of restingAmplitude: exp(-I_g p/sigma_A) in place of exp(-I_g/I_A) (a thin or slow layer keeps A_rest, a thick fast one A: the DEM's stop at a Froude number); 0: by I_A | no | 0 | [0, inf)
        initialFluidity | local: g = p/(rho nu_local) at the start (a written, non-uniform field is read: a restart); read: the file's field | no | read if the file exists, else local | local, read
        materialFraction | phase fraction (interFoam) below which a cell takes the local model's nu, not the fluidity's (0: none) | no | 0 | [0, 1]
    \endtable
    What it solves. The fluidity g = gammaDot/mu [1/s] (mu = |tau|/p_mean)
    is a volScalarField, fluidity.<nu name> (fluidity.nu in single-phase
    solvers, fluidity.nu1 for interFoam's first phase), solved from the old
    time's value whenever correct() sees a new U or p (interFoam corrects
    the viscosity three times per step, twice with the same U and p):

        t0 (w ddt(g) + div(F g) - g div(F)) - div(A^2 d^2 w_f grad g)
            = w (Su + Sp g),

    (with restingAmplitude > 0, A^2 d^2 becomes D(g) = d^2 (A^2 + (A_rest^2
    - A^2) exp(-I_g/I_A)) of the old g, I_g = mu g d sqrt(rhoS/p): the core's
    (5); each face the mean of D(g) over the fluidities between its two
    sides' g (a wall face: its cell's and its own), the steady flux through
    it where D depends on g (Kirchhoff; core fluidityDiffusionSecant): the
    mean of the two sides' D gave a wall at g = 0 the resting length over
    half a cell, a sink of fluidity that fell only as the cells did (a
    20 d layer 7.9 % slow on 32 cells): a long cooperativity length at
    rest, a short one in flow,
    so the flowing branch ends at a saddle-node h_stop below h_start and
    the rest state starts only above h_start; with amplitudeStress sigma_A
    the exponent is I_g p/sigma_A = mu g d sqrt(rhoS p)/sigma_A: at one
    angle a thin layer keeps the long length, a thick one the short;
    validation/nonLocal fits both),
    i.e. t0 w Dg/Dt: the fluidity is the material's, moved by its
    volumetric flux F (interFoam: alphaPhi0.<phase>; else alpha_f phi, or
    phi in single-phase solvers; upwind) and diffused only through it.
    w is the phase fraction alpha.<phase> clipped to [0, 1] (1 without
    one) and w_f = min(w_own, w_nei) on each face, so a free surface
    passes no flux (dg/dn = 0 whatever the air holds) and a cell the
    grains leave keeps no say. Without this the air kept the fluidity of
    the grains that had left it and fed it back through the surface: a
    spreading deposit 5 d thick at 23 degrees, below h_stop = 7.5 d, still
    flowed at 0.015 m/s after 2 s (validation/nonLocal/deposit). Su >= 0
    and Sp <= 0 the core's linearisation of s(g) = g (mu - etaG(mu g)) at
    the current g (fluiditySource), with mu = |tau|/p_mean from the
    current velocity and the last viscosity: the stress the momentum
    equation carries, its faces' viscous tractions w_f nu_f snGrad(U)
    averaged into the cell (a free surface carries none: otherwise the
    air's shear, times the grains' nu interpolated to the face, put mu at
    its bound in the surface cells; ChialvoSunSundaresan.C, stressRatio; the
    cell's own rho nu 2|D| misjudges it where nu ~ 1/g varies steeply, at
    a base where g -> 0: 7.8 % low in u_s on 32 cells, first order). Then

        nu = p_mean/(rho g),

    since tau = mu p_mean and gammaDot = mu g give tau/(rho gammaDot) =
    p_mean/(rho g), with the model's floor and cap (nuMin, nuMax, capForm;
    g = 0 gives nuMax). On the faces of non-coupled patches nu is that of
    the mean fluidity of the half cell next to the face, (g_b + g_c)/2,
    and the face's p: the wall stress of g rising linearly from g_b = 0 at
    a rough base (g_b alone would put nuMax on the wall). The matrix is an
    M-matrix (Euler ddt, orthogonal mesh), so g >= 0; a g < 0 (from a
    non-orthogonal correction or another ddt scheme) is clipped to 0 and
    counted at write times.
    - Why the lag is stable: mu is the stress ratio the momentum equation
      has just transmitted, not a function of the viscosity's own update;
      where the momentum balance fixes the stress (layer flows, shear
      cells) mu does not depend on the lag at all, and g then relaxes
      towards its state at the rate 1/t0 of an implicit update. mu is
      bounded by eta_hard(I = 1) of the law (the edge of dense flow; the
      hard law never exceeds etaS + alpha1), so a spike of tau/p where p
      is small cannot make g grow without bound. (But see the 2-D layer
      with the predictor on, below.)
    - The source is the material's: weighted by w, and cells without
      contact pressure (p_mean <= 0) carry none (the air's small positive
      pressure would otherwise make it a sink of fluidity).
    - A = 0 gives the local law's steady states (s(g) = 0 at g = g_loc;
      the faces then take the cell's g), but g still relaxes over t0.
      Small A converges to it only once the mesh resolves xi: a base's
      g = 0 acts over at least half a cell.
    - Steady solvers (simpleFoam: ddtSchemes steadyState) drop t0 ddt(g),
      so g jumps to the fluidity of the lagged mu at every iteration: the
      shear cell blew up at its 112th SIMPLE iteration; with
      relaxationFactors { fields { "fluidity.*" 0.3; } } (gEqn.relax() and
      g.relax() take the usual entries) it ran its 40000 iterations. Not
      checked against a reference: prefer a transient solver.
    - timeScale: only the transient; Kamrin & Henann take t0 ~
      d/sqrt(p/rhoS) (4e-3 s for glass beads of 1 mm under 150 Pa). A few
      of that is a sensible value; much larger slows every start and stop
      by t0/(mu - mu_s).
    The fluidity's boundary conditions come from its field file in the
    start time's directory (0/fluidity.nu1); without the file every
    non-coupled patch is zeroGradient (no sink anywhere: walls do not stop
    a layer) and the start-up report says so:
    - a rough base: fixedValue 0 (a perfect sink of fluidity; h_stop =
      (pi/2) A d/sqrt(mu - mu_s), stoppingHeight of the core);
    - a partial sink g = l_b dg/dn: type mixed; the model sets its
      refValue 0, refGradient 0 and valueFraction 1/(1 + l_b deltaCoeffs)
      from baseLength (l_b = baseLength d; h_stop = xi atan(xi/l_b)); the
      file's values of these are ignored;
    - a free surface, a smooth wall, the top of the atmosphere:
      zeroGradient.
    g = 0 everywhere is a steady state (unstable above h_stop), so a layer
    released from rest with g = 0 never starts: initialFluidity local
    gives g = p_mean/(rho nu_local) > 0 (the capped local model's
    gammaDot/mu; the first nu is the local model's), in each cell when its
    pressure is first positive (interFoam's first pressure is negative in
    the grains until p_rgh is solved and the law's relaxed pressure has
    followed it); a restart whose start time holds a written (non-uniform)
    fluidity continues from it. fvSolution needs a solver for "fluidity.*"
    (asymmetric, for the transport: PBiCGStab with DILU). writeFields on adds xi.<nu name>, the cooperativity
    length A d/sqrt|mu - mu_s| (capped) at the cells' mu. At every write
    time the model prints the loaded region's extent L along g (else its
    largest extent) over xi at the mean stress ratio, and whether the
    non-local term matters there (L/xi < 40: a layer's surface velocity
    changes by ~1.8 xi/L > 5 %); with restingAmplitude also the rest
    state's xi and L/xi at A_rest and h_start (its closed form).
    Tested (tests/openfoam/nonLocalChute.sh, interFoam, h = 10 d at 25
    degrees, A = 1): u_s within 1.1 % of the 1-D reference on 32 cells
    (0.5 % on 64), with a Robin base as well, and with restingAmplitude 2.5
    (A = 0.3, I_A = 3e-3) within 0.3 % of its reference on 32 cells, and by
    stress (amplitudeStress 0.2 Pa) within 0.1 % (+0.24, +0.23 % on 64,
    128 cells; with the faces' mean of the sides' D: -2.1 and -3.4 % on 32);
    on the DEM chain's layers: validation/nonLocal/openFoamChain; h = 4 d <
    h_stop stops; A = 0 within 0.3 % of the option absent; 2 ranks =
    serial. By stress at the DEM calibration (hardCase.sh <case>
    nonLocalByStress): the layer from rest above and below h_stop and the
    pile at rest pass; the column collapse stops in the published band but
    leaves 1 of its 76 floor cells at alpha 0.492. The stability
    suite's hard cases with it (tests/openfoam/hardCase.sh <case> nonLocal,
    A = 1.23): the same layer from rest within 1.1 % of the reference
    (predictor on), below h_stop at rest; the pile at rest (predictor on,
    fluxVelocity and diffusionCorrectors: |U| 2.5e-10 m/s), fluidity >= 0.
    The column collapse (predictor off) comes to rest (from 0.40 s, local
    0.49 s; runout 2.50, height 0.844, in the published band), but some air
    is trapped under its deposit (4 of its 69 floor cells below alpha 0.5,
    least 0.42; local: none, least 0.58): the air next to the grains,
    whose fluidity no source keeps up, sits at nuMax. materialFraction 0.3
    (the local model's nu where alpha < 0.3) removes it (every floor cell
    at alpha >= 0.51; runout 2.44, height 0.851) but lets a thin film of
    the free surface's cells, at the local law, run off a larger deposit
    on a slope; 0.5 does so on the small one too. So the default is 0 and
    0.3 a set-up for collapses onto a floor (validation/nonLocal/
    columnCollapse). A finite mass on a slope
    (tests/openfoam/nonLocalDeposit.sh) stops, no thicker than h_stop; the
    local law's does not; against the DEM's deposit:
    validation/nonLocal/deposit. Cost: correct() 1.46 times the local
    one's (validation/nonLocal/openFoamCost).

    Solver set-ups known to fail, each warned at run time (setUpCheck.C
    gives the measurements; validation/stability/setUpWarnings reruns them):
    - momentumPredictor on (PIMPLE) without the fluxVelocity fvOption,
      diffusionCorrectors or diffusionNumberLimit: a plug or static zone
      next to a flowing one settles on a wrong velocity or blows up (plug
      channel: centre speed 1.3-1.7 m/s against the law's 0.17). Layer
      flows: fluxVelocity with p_rgh relTol 0; outflows and deposits:
      diffusionCorrectors; or the predictor off.
    - fluxVelocity with a loosely solved pressure (relTol > 0) and
      regularisation paper: oscillates; relTol 0.
    - fluxVelocity with the predictor off: not needed, and on a coarse mesh
      it changes the answer (silo: rate -18 % with the outlet at the orifice).
    - nuMax with I_cap > 1e-2 at the material's pressure: the cap is
      below the flowing law (plug channel, shear cell 25-28 % fast, silo
      rate falling with the fill, collapse not stopping, at nuMax 1e-2).
    - diffusionCorrectors with shearRateFraction > 0 and the paper's law, or
      with shearRateFraction >= 1e-2: too few correctors (silo rate spread
      7-12 %).
    - the nonLocal option with momentumPredictor on in a scene resolved in
      more than one direction, without diffusionCorrectors: a flat layer at
      rest (tests/openfoam/cases/pileAtRest, fluxVelocity) reached 7 m/s
      within 1 s, also with g frozen; the column collapse with the deposit
      set-up, 40 m/s within 2 ms. Below t0 the option's nu = p/(rho g) does
      not fall with the shear rate as the local law's does, so where it is
      capped (near a free surface, where the local law yields) the cap's
      diffusion number nuMax dt/dx^2 stays: the pile is stable at nuMax 1
      and unstable at 10 and 100. With diffusionCorrectors it stays bounded
      (the pile at rest for 1 s, Co ~ 1e-9; the 2-D periodic layer; the
      collapse at rest from 0.44 s, its deposit holding air as with the
      predictor off: validation/nonLocal/columnCollapse), as with
      the predictor off (validation/nonLocal/predictorOn). A 1-D layer
      needs neither.
    Not detected, so not warned: with the predictor on, a silo or a
    collapse needs diffusionCorrectors (or, at large caps, the deposit
    set-up above) rather than fluxVelocity alone; a 2-D periodic layer of
    64 cells across with fluxVelocity at dt 1e-4 s blows up with the local
    model too when released from the non-local profile (from its own
    steady state it runs; validation/nonLocal/predictorOn); with the
    predictor off, a layer flow driven through its viscosity reaches its
    steady state very slowly.

SourceFiles
    ChialvoSunSundaresan.C

\*---------------------------------------------------------------------------*/

#ifndef ChialvoSunSundaresan_H
#define ChialvoSunSundaresan_H

#include "viscosityModel.H"
#include "dimensionedScalar.H"
#include "volFields.H"

#include "setUpCheck.H"

#include "localRheology.hpp"
#include "nonLocalFluidity.hpp"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace viscosityModels
{

/*---------------------------------------------------------------------------*\
                    Class ChialvoSunSundaresan Declaration
\*---------------------------------------------------------------------------*/

class ChialvoSunSundaresan
:
    public viscosityModel
{
    // Private data

        dictionary ChialvoSunSundaresanCoeffs_;

        granular::Material material_;
        granular::ModelConstants constants_;
        granular::Regularisation regularisation_;

        //- Which pressure p stands for (normalStressRatio)
        granular::ContinuumPressure continuumPressure_;

        //- The well-posed form of the stress-ratio law (regularisation
        //  wellPosed), or the paper's law (regularisation paper)
        bool wellPosed_;
        granular::WellPosedForm wellPosedForm_;

        //- Bulk density [kg/m3]: converts kinematic pressure and nu
        scalar rho_;

        //- Name of the pressure field
        word pName_;

        Switch writeFields_;

        //- Relaxation factor in (0, 1] of the pressure the law sees, per
        //  time step (1: the solver's pressure as it is)
        scalar pressureRelaxation_;

        //- The relaxed pressure [Pa] and its value at the end of the
        //  previous time step (pressureRelaxation < 1)
        autoPtr<volScalarField> pRelaxed_;
        autoPtr<volScalarField> pRelaxedOld_;
        label pRelaxedTimeIndex_;

        volScalarField nu_;

        //- I, gammaHat, eta, solidFraction and regime, when writeFields is on
        PtrList<volScalarField> diagnostics_;

        //- Warnings for solver set-ups known to fail
        setUpCheck setUpCheck_;

        //- The non-local option (entry nonLocal): on, A, t0 [s], l_b/d,
        //  initialFluidity local, the bound of mu
        bool nonLocal_;
        granular::NonLocalConstants nonLocalConstants_;
        //- The optional flow-dependent amplitude (restingAmplitude 0: off)
        granular::FlowDependentAmplitude amplitudeDependence_;
        scalar timeScale_;
        scalar baseLength_;

        //- Phase fraction below which a cell takes the local model's nu
        scalar materialFraction_;
        bool initialFluidityLocal_;
        bool initialFluiditySet_;
        scalar maxStressRatio_;

        //- The fluidity g [1/s] and, with writeFields, xi [m]
        autoPtr<volScalarField> fluidity_;

        //- CPU time [s] and count of correct() (debug switch on)
        scalar correctCpuTime_;
        label correctCalls_;

        //- The time index, U and law's pressure of the last fluidity solve
        label solveTimeIndex_;
        vectorField solveU_;
        scalarField solveP_;

        //- initialFluidity local: the cells whose fluidity has started
        //  from the local model's (once their pressure is positive)
        boolList started_;
        bool allStarted_;

        autoPtr<volScalarField> cooperativityLength_;

        //- The mean stress ratio over the loaded cells at the last solve
        scalar meanStressRatio_;


    // Private Member Functions

        //- Stop at an entry of ChialvoSunSundaresanCoeffs the model does
        //  not know
        void checkCoeffsEntries() const;

        //- Read and check the coefficients dictionary
        void readCoeffs();

        //- The inertial number below which nuMax caps the law at pressure p
        //  [Pa] (0 without contact pressure)
        scalar capInertialNumber(const scalar p) const;

        //- What the set-up check needs to know of the law
        setUpCheck::law setUpLaw() const;

        //- The pressure [Pa], or an empty tmp before the solver creates it
        tmp<volScalarField> dynamicPressure() const;

        //- The pressure the law sees: p relaxed towards the solver's
        //  pressure by pressureRelaxation per time step
        const volScalarField& lawPressure(const volScalarField& p);

        //- Print the constants and the law's ill-posed ranges
        void reportLaw() const;

        //- gammaDot = 2|D| from the core, cells and boundary faces
        tmp<volScalarField> shearRate() const;

        //- The well-posed form, or null for the paper's law
        const granular::WellPosedForm* wellPosedForm() const
        {
            return wellPosed_ ? &wellPosedForm_ : nullptr;
        }

        //- Calculate and return the laminar viscosity
        tmp<volScalarField> calcNu
        (
            const volScalarField& shearRate,
            const volScalarField& p
        ) const;

        //- Read the nonLocal sub-dictionary (if there)
        void readNonLocal(const dictionary& dict);

        //- The fluidity's name, fluidity.<nu name>
        word fluidityName() const;

        //- Create the fluidity (first correct() with a pressure): read
        //  or from the local model's viscosity nuLocal
        void createFluidity
        (
            const volScalarField& nuLocal,
            const volScalarField& p
        );

        //- The work of correct()
        void correctViscosity();

        //- Whether the time step, U or p changed since the last fluidity
        //  solve (and then remember them), the same on every rank
        bool changedSinceSolve(const volScalarField& p);

        //- initialFluidity local: g = p_mean/(rho nuLocal) in the cells
        //  of the material whose pressure is positive for the first time
        void startFluidity
        (
            const volScalarField& nuLocal,
            const volScalarField& p
        );

        //- mu = |tau|/p_mean in the cells, tau from the faces' viscous
        //  tractions with the current nu_ and U
        //  (faceFraction: materialFaceFraction, the material's faces)
        tmp<scalarField> stressRatio
        (
            const volScalarField& p,
            const surfaceScalarField& faceFraction
        ) const;

        //- The phase fraction alpha.<phase> (interFoam), or nullptr
        const volScalarField* phaseFraction() const;

        //- The material's share of each face: min(alpha_own, alpha_nei)
        //  of the phase (clipped to [0, 1]); 1 without a phase fraction
        tmp<surfaceScalarField> materialFaceFraction() const;

        //- The material's volumetric flux (interFoam: alphaPhi0.<phase>;
        //  else alpha_f phi, or phi); invalid if the solver has no phi
        tmp<surfaceScalarField> materialFlux() const;

        //- The fluidity's diffusion coefficient on the faces [m2]: A^2 d^2,
        //  or with restingAmplitude the mean of D(g) over the old g of the
        //  face's two sides (fluidityDiffusionSecant)
        tmp<surfaceScalarField> fluidityDiffusion
        (
            const scalarField& mu,
            const volScalarField& p
        ) const;

        //- One implicit update of the fluidity at stress ratio mu
        void solveFluidity
        (
            const scalarField& mu,
            const volScalarField& p,
            const surfaceScalarField& faceFraction
        );

        //- nu = p_mean/(rho g), capped, cells and non-coupled patches
        tmp<volScalarField> fluidityNu(const volScalarField& p) const;

        //- The fluidity's nu where the phase fraction is >= materialFraction,
        //  the local model's elsewhere (the other phase)
        tmp<volScalarField> materialNu
        (
            const tmp<volScalarField>& nuFluidity,
            const volScalarField& shearRate,
            const volScalarField& p
        ) const;

        //- Update the diagnostic fields (writeFields on) and report the
        //  cells on the rate-weakening branch (at write times)
        void updateDiagnostics
        (
            const volScalarField& shearRate,
            const volScalarField& p
        );


public:

    //- Runtime type information
    TypeName("ChialvoSunSundaresan");


    // Constructors

        //- Construct from components
        ChialvoSunSundaresan
        (
            const word& name,
            const dictionary& viscosityProperties,
            const volVectorField& U,
            const surfaceScalarField& phi
        );


    //- Destructor
    virtual ~ChialvoSunSundaresan() = default;


    // Member Functions

        //- Return the laminar viscosity
        virtual tmp<volScalarField> nu() const
        {
            return nu_;
        }

        //- Return the laminar viscosity for patch
        virtual tmp<scalarField> nu(const label patchi) const
        {
            return nu_.boundaryField()[patchi];
        }

        //- Correct the laminar viscosity
        virtual void correct();

        //- Read transportProperties dictionary
        virtual bool read(const dictionary& viscosityProperties);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace viscosityModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
