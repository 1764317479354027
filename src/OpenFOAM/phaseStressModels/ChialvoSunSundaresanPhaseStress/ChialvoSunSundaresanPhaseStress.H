/*---------------------------------------------------------------------------*\
Class
    Foam::RASModels::ChialvoSunSundaresanPhaseStress

Description
    Granular rheology of Chialvo, Sun & Sundaresan (PRE 85, 021305, 2012) as
    the particle-phase stress of twoPhaseEulerFoam: the whole rheology of the
    granular phase (no kinetic theory beside it), selected like the
    phasePressure model in constant/turbulenceProperties.<particles>:

        sigma_s = p_s I - 2 alpha rho_s nu_s dev(D),
        p_s     = r (k_p/d) s(alpha) pHat(alpha, gammaHat_p),
        nu_s    = eta(I, gammaHat) (p_s/r) / (rho_s alpha gammaDot),

    with gammaDot = 2|dev(D)|, I = gammaDot d/sqrt(p_s/(r rho_s)), gammaHat =
    gammaDot d/sqrt(k/(rho_s d)) (gammaHat_p from k_p = min(k, d
    pressureStiffnessMax)), pHat the paper's three-regime pressure law
    and eta its stress-ratio law (the well-posed form by default), all from
    the constitutive core (src/granularRheology). The solid fraction alpha
    is the solver's phase fraction: where the grains dilate (an orifice, a
    free fall) their pressure falls as the law says, and where they shear
    faster at one alpha it rises. Why this hook and not a
    frictionalStressModel under kineticTheory: the law is the whole stress in
    all three regimes; beside kinetic theory's collisional pressure its
    inertial branch would count twice, and the frictional model's pressure
    gets no shear rate.

    Where it departs from the law, and why:
      - s(alpha) = 1 - (1 - (alpha/phiDilute)^2)^3 below phiDilute, 1 above:
        the law's inertial branch does not vanish as alpha -> 0; s makes p_s
        vanish like alpha^2 (kinetic theory's collisional pressure) and
        leaves the law unchanged for alpha >= phiDilute (default 0.45, where
        the paper's fit begins).
      - the quasi-static branch alphaQS (alpha - phiC)^(2/3) has an unbounded
        slope at phiC (1e13 Pa for glass beads at a pile's pressures); it is
        shifted so that dp_s/dalpha <= pPrimeMax there (default 10 k/d):
        this moves a static packing's alpha by less than the shift (1e-6),
        not its pressure, which statics fix.
      - the particle pressure's grains have k/d <= pressureStiffnessMax
        (default 3e6 Pa, the stiffness measured to run; nu_s keeps the
        grains' k): twoPhaseEulerFoam cannot carry stiffer ones. A pile
        poured at phiC under air (tests/openfoam/eulerPileAtRest.sh) falls
        freely for its first step (g dt ~ 1 mm/s, the solver does not resolve
        the packing's sound); at phiC the law's intermediate branch gives
        that transient shear (k/d) alphaInt gammaHat^(1/2) ~ k^(3/4), 2.4
        times the pile's weight at k = 2.6e5 N/m, 1.4 MPa at 1 1/s for glass
        beads, and its slope in alpha below phiC ~ k^(9/8) is not bounded by
        pPrimeMax; the next steps launched grains at m/s and the pile lost
        16-83 % of them at k/d = 2.6e7 to 7e10 Pa. Bounding pPrimeMax alone
        or the explicit rate coupling (measured) does not help. The bound
        changes little where statics or inertia set the state: the inertial
        branch is k-independent, and at a given p and gammaDot the law's
        solid fraction moves by at most 5e-4 for p <= 100 Pa, 1.7e-3 at
        1 kPa, 8e-3 at 10 kPa (glass beads, gammaDot <= 100 1/s).
      - gammaHat_p, the shear rate the pressure sees, follows gammaDot over
        a strain rateStrain (default 0.1; d gammaHat_p/dt = (gammaHat -
        gammaHat_p) max(gammaHat, gammaHat_p)/rateStrain, once per step):
        with p_s following the rate at once, a layer set shearing from rest
        lifts off its base (its dilation rate raises its own pressure).
        Exact in steady flow.
      - r = normalStressRatio (default 1): the phase's isotropic pressure
        stands for the gradient-direction normal stress sigma_zz = r p_mean
        (the law's pressure is the mean one; the DEM's r is about 1.05).

    How the pressure reaches the momentum balance. v1912's twoPhaseEulerFoam
    takes the particle pressure only as pPrime grad(alpha) (with
    implicitPhasePressure, implicitly in the alpha equation). pPrime is this
    model's dp_s/dalpha, and the interpolation scheme particlePressureSecant
    (this library, required in fvSchemes: checked at the first time step)
    weights it per face so that the face's coefficient is the secant of p_s
    between the two cells: the linear mean of the two slopes overstates the
    force where alpha jumps (a free surface, the edge of a static zone) and
    a packing explodes into it; the harmonic mean understates it and grains
    fall into the packing unopposed (both measured). The rest of grad(p_s),
    the change through the shear rate (in an inertial layer at uniform alpha
    it carries the whole weight), is added explicitly by divDevRhoReff: per
    face the change of p_s between the two shear rates at the faster cell's
    alpha, reconstructed to the cells (rateGradient on, the default).

    What it cannot do: twoPhaseEulerFoam has no momentum predictor, so where
    nu_s is at its cap nuMax (plugs, static zones) a cell's velocity moves by
    one Jacobi sweep of the viscous operator per corrector; a plug then
    accelerates at about dx^2/(4 nuMax dt) of its real rate. A chute started
    from rest creeps for seconds: start such flows moving (the tutorial's
    chute starts in the local law's steady layer). Where a flow and its
    static zones form (a silo's start) the step sets the state they form in,
    and the rate keeps it: the silo's W at maxCo 0.2 throughout is 11-14 %
    above a run at maxCo 0.025 (D = 6, 12 d); with the first 0.1 s at 0.025,
    then 0.2, it is within 0.1 % of it at 12 d, +4.5 % at 6 d, where the
    static zones still grow after 0.1 s; a start at 0.0125 lowers it by
    another 1.3 % at 12 d (the silo tutorial's runSolver runs such a start;
    validation/demToContinuum/silo). A predictor solving the phase's
    momentum equation with the last pressure's forces was tried: explicit
    in alpha it launches a packing off its base, with the particle pressure's
    change over the step implicit it changes the silo's discharge rate by
    15-20 % with the time step (validation/demToContinuum/silo/record.md).

Usage
    In constant/turbulenceProperties.particles:
    \verbatim
    simulationType  RAS;
    RAS
    {
        RASModel        ChialvoSunSundaresan;   // libgranularRheologyFoam
        turbulence      on;
        printCoeffs     on;

        ChialvoSunSundaresanCoeffs
        {
            d           1e-3;   // particle diameter [m] (= the phase's d)
            rhoS        2500;   // solid density [kg/m3] (= the phase's rho)
            k           2568;   // contact stiffness k_n [N/m]
            mu          0.5;    // or the constants: #include "granularRheologyCoeffs"
            nuMax       10;     // [m2/s]
        }
    }
    \endverbatim
    In system/fvSchemes (for phase particles):
    \verbatim
    interpolationSchemes
    {
        default         linear;
        "interpolate\(.*pPrime\.particles.*\)" particlePressureSecant particles;
    }
    \endverbatim
    and in system/fvSolution, solvers { "alpha.particles.*" { ...;
    implicitPhasePressure yes; } } (the law's pressure is stiff near phiC).

    The entries (the law's constants as in the viscosity model: mu, or phiC
    etaS alphaQS, and any of the constants' names to override them):
    \table
        Property       | Description                              | Required | Default
        d              | particle diameter [m], > 0, the phase's d | yes  |
        rhoS           | solid density [kg/m3], > 0, the phase's rho | yes |
        k              | contact stiffness [N/m], > 0              | yes  |
        mu             | friction [0, 1]: the paper's Tables I, II | yes (or the constants) |
        softness       | off: the hard-particle law (alpha2 = 0)   | no   | on
        regularisation | wellPosed or paper (ill posed below I ~ 0.03) | no | wellPosed
        nuMax          | cap of nu_s [m2/s], > 0                   | yes  |
        gammaDotMin    | shear-rate floor of nu_s [1/s], > 0       | no   | 1e-6
        normalStressRatio | r in (0.5, 2]: p_s is r p_mean         | no   | 1
        phiDilute      | dilute limit, (0, phiC)                   | no   | 0.45
        pressureStiffnessMax | bound of the particle pressure's k/d [Pa], >= 0 (0: the grains' k) | no | 3e6
        pPrimeMax      | bound of dp_s/dalpha at phiC [Pa], >= 0 (0: the law's) | no | 10 k/d
        rateStrain     | strain over which p_s follows the shear rate, (0, 10] | no | 0.1
        rateGradient   | add the rate part of grad(p_s) (off: as v1912's kinetic theory) | no | on
        writeFields    | also write I, gammaHat, eta, regime       | no   | off
    \endtable
    When to change them: nuMax as for the viscosity model (the cap must lie
    well above the flowing material's nu_s); normalStressRatio to the DEM's
    sigma_zz/p where a chute's or a layer's velocity matters;
    pressureStiffnessMax and pPrimeMax (10 k/d of the pressure's grains)
    only to study the model (above 3e6 Pa the model prints a warning);
    rateStrain and rateGradient only to study the model.

    Written always: the particle pressure ps.<phase> [Pa], the shear rate
    shearRate.<phase> and pressureShearRate.<phase> [1/s] (read back on
    restart).

SourceFiles
    ChialvoSunSundaresanPhaseStress.C

\*---------------------------------------------------------------------------*/

#ifndef ChialvoSunSundaresanPhaseStress_H
#define ChialvoSunSundaresanPhaseStress_H

#include "RASModel.H"
#include "eddyViscosity.H"
#include "PhaseCompressibleTurbulenceModel.H"
#include "ThermalDiffusivity.H"
#include "EddyDiffusivity.H"
#include "phaseModel.H"

#include "localRheology.hpp"
#include "phasePressure.hpp"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace RASModels
{

/*---------------------------------------------------------------------------*\
               Class ChialvoSunSundaresanPhaseStress Declaration
\*---------------------------------------------------------------------------*/

class ChialvoSunSundaresanPhaseStress
:
    public eddyViscosity
    <
        RASModel<EddyDiffusivity<ThermalDiffusivity
        <
            PhaseCompressibleTurbulenceModel<phaseModel>
        >>>
    >
{
    typedef eddyViscosity
    <
        RASModel<EddyDiffusivity<ThermalDiffusivity
        <
            PhaseCompressibleTurbulenceModel<phaseModel>
        >>>
    > baseModel;

    // Private data

        const phaseModel& phase_;

        granular::Material material_;
        //- The grains of the particle pressure law: material_ with k/d
        //  bounded by pressureStiffnessMax
        granular::Material pressureMaterial_;
        granular::ModelConstants constants_;
        bool wellPosed_;
        granular::WellPosedForm wellPosedForm_;
        //- The dilute factor and the bounded quasi-static slope
        granular::PhasePressureForm form_;

        //- nuMax, gammaDotMin (nuMin 0, hard cap)
        granular::Regularisation regularisation_;

        //- What the phase's pressure stands for (normalStressRatio)
        granular::ContinuumPressure continuumPressure_;

        //- Add the part of grad(p_s) through the shear rate
        Switch rateGradient_;

        //- The strain over which the shear rate the pressure law sees
        //  follows the flow's (rateStrain)
        scalar rateStrain_;

        Switch writeFields_;

        //- gammaDot = 2|dev(D)| [1/s], updated by correct()
        volScalarField shearRate_;

        //- The shear rate the pressure law sees [1/s]: gammaDot relaxed
        //  over the strain rateStrain, once per time step
        volScalarField pressureShearRate_;
        scalarField pressureShearRateOld_;
        label pressureShearRateTimeIndex_;

        //- Particle pressure p_s [Pa] at the current alpha and pressureShearRate_
        //  (zero gradient on walls and open patches)
        mutable volScalarField ps_;

        //- I, gammaHat, eta and regime, when writeFields is on
        PtrList<volScalarField> diagnostics_;

        //- Time indices of the last calls of pPrime() and of the secant
        //  weights by the interpolation scheme: the set-up check (correct)
        mutable label pPrimeTimeIndex_;
        mutable label schemeTimeIndex_;

        //- Whether the set-up has been checked (at the first correct())
        bool setUpChecked_;


    // Private Member Functions

        //- Read and check the coefficients
        void readCoeffs();

        //- Print the law and the phase-pressure set-up
        void report() const;

        //- p_s [Pa] at alpha and gammaDot [1/s]
        scalar pressure(scalar alpha, scalar gammaDot) const;

        //- p_s from alpha_ and shearRate_ into ps_
        void updatePressure() const;

        //- dp_s/dalpha [Pa] at alpha and gammaDot [1/s], at least the floor
        scalar tangent(scalar alpha, scalar gammaDot) const;

        //- How a face's p_s difference splits (faceSplit)
        struct FaceSplit
        {
            scalar dAlpha;      // alpha_N - alpha_P
            scalar secant;      // of p_s in alpha at the slower shear rate
            scalar rateChange;  // of p_s with the shear rate at one alpha
            scalar weight;      // of the owner's tangent in the coefficient
            scalar coefficient; // w t_P + (1 - w) t_N
        };
        //- A cell's solid fraction and shear rate, and p_s and its tangent
        //  there (computed once per cell, shared by the cell's faces)
        struct CellState
        {
            scalar alpha;
            scalar gammaDot;
            scalar p;           // pressure(alpha, gammaDot)
            scalar tangent;     // tangent(alpha, gammaDot)
        };
        CellState cellState(scalar alpha, scalar gammaDot) const;
        FaceSplit faceSplit(const CellState& own, const CellState& nei) const;

        //- The splits of the internal faces, then of each coupled patch's,
        //  and the inputs they came from (alpha and pressureShearRate_ in
        //  the cells and across the coupled patches): the scheme's weights
        //  and the rate-gradient force of one step share them
        mutable List<FaceSplit> splits_;
        mutable scalarField splitInputs_;
        const List<FaceSplit>& faceSplits() const;

        //- A face field from the faceSplit of each internal and coupled
        //  face (0 on other patches): value(split, facei, patchi or -1)
        template<class FaceFunction>
        tmp<surfaceScalarField> perFace
        (
            const word& name,
            const dimensionSet& dims,
            const FaceFunction& value
        ) const;

        //- dp_s/dalpha in each cell at its own shear rate
        tmp<volScalarField> pressureSlope() const;

        //- The part of grad(p_s) the solver's pPrime grad(alpha) leaves out
        tmp<volVectorField> rateGradientForce() const;

        //- nu_s is set by correct()
        void correctNut()
        {}

        //- grad(U) of the grains, with face velocities weighted by alpha
        tmp<volTensorField> grainVelocityGradient() const;

        //- Relax pressureShearRate_ towards shearRate_ (once per step)
        void relaxPressureShearRate();

        void updateDiagnostics();

        //- At the end of the first time step: stop if the solver's
        //  particle-pressure coefficient was not interpolated with
        //  particlePressureSecant (a known failure)
        void checkSetUp();

        //- No copy construct
        ChialvoSunSundaresanPhaseStress
        (
            const ChialvoSunSundaresanPhaseStress&
        ) = delete;

        //- No copy assignment
        void operator=(const ChialvoSunSundaresanPhaseStress&) = delete;


public:

    //- Runtime type information
    TypeName("ChialvoSunSundaresan");


    // Constructors

        ChialvoSunSundaresanPhaseStress
        (
            const volScalarField& alpha,
            const volScalarField& rho,
            const volVectorField& U,
            const surfaceScalarField& alphaRhoPhi,
            const surfaceScalarField& phi,
            const phaseModel& transport,
            const word& propertiesName = turbulenceModel::propertiesName,
            const word& type = typeName
        );


    //- Destructor
    virtual ~ChialvoSunSundaresanPhaseStress() = default;


    // Member Functions

        virtual bool read();

        virtual tmp<volScalarField> nuEff() const
        {
            return this->nut();
        }

        virtual tmp<scalarField> nuEff(const label patchi) const
        {
            return this->nut(patchi);
        }

        //- Not defined for this model
        virtual tmp<volScalarField> k() const;

        //- Not defined for this model
        virtual tmp<volScalarField> epsilon() const;

        //- Zero: no fluctuation stress
        virtual tmp<volSymmTensorField> R() const;

        //- dp_s/dalpha at fixed shear rate [Pa]
        virtual tmp<volScalarField> pPrime() const;

        //- Face interpolate of pPrime with the secant weights
        virtual tmp<surfaceScalarField> pPrimef() const;

        //- Per face, the weight w of the owner's pPrime that makes
        //  w pPrime_P + (1 - w) pPrime_N the secant of p_s between the
        //  cells: the interpolation scheme particlePressureSecant
        tmp<surfaceScalarField> pPrimeWeights() const;

        //- pPrimeWeights, for the interpolation scheme (recorded for the
        //  set-up check)
        tmp<surfaceScalarField> schemeWeights() const;

        //- The deviatoric stress -alpha rho nu_s dev(twoSymm(grad U))
        virtual tmp<volSymmTensorField> devRhoReff() const;

        //- Divergence of the deviatoric stress, plus the rate part of
        //  grad(p_s) (rateGradient)
        virtual tmp<fvVectorMatrix> divDevRhoReff(volVectorField& U) const;

        //- Shear rate, p_s and nu_s from the current velocity
        virtual void correct();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace RASModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
