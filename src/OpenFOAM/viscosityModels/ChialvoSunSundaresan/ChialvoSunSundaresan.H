/*---------------------------------------------------------------------------*\
Class
    Foam::viscosityModels::ChialvoSunSundaresan

Description
    Granular rheology of Chialvo, Sun & Sundaresan (PRE 85, 021305, 2012) as
    a generalised-Newtonian viscosity: sigma = p (I - eta S_hat) gives

        nu = eta(I, gammaHat) p / (rho gammaDot),   gammaDot = 2|D|,

    with I = gammaDot d/sqrt(p/rhoS) and gammaHat = gammaDot d/sqrt(k/(rhoS d)).
    p is the solver's pressure field (dynamic [Pa] or kinematic [m2/s2],
    recognised from its dimensions), looked up when first needed.
    Every number is computed by the constitutive core (src/granularRheology).

    regularisation wellPosed (the default) evaluates the well-posed form of
    the law from the core (Barker & Gray 2017 below I_N, joined C1; softness
    kept rate-strengthening); regularisation paper the law as published,
    which is ill posed below I ~ 0.03 (both printed at start-up).

    pressureRelaxation w < 1 makes the law see p_law = p_law_old +
    w (p - p_law_old), updated once per time step (exact at steady state).
    Where nu is large the solver's pressure responds to velocity errors
    amplified by nu; fed back into nu at once (nu ~ p) that loop can run
    away. The relaxed pressure is written with the fields for restarts.

    normalStressRatio r (default 1, the paper's: p is the mean pressure
    tr(sigma)/3) reads p as the normal stress in the gradient direction
    instead: the model has no normal-stress differences, but the law is
    measured against the mean pressure while a chute's momentum balance fixes
    tau/sigma_zz. The law is evaluated at p_mean = p/r and nu = eta(I(p/r),
    gammaHat) (p/r)/(rho gammaDot); r = sigma_zz/p_mean of the DEM in simple
    shear (about 1.05), in (0.5, 2].

    Viscosity bounds: gammaDot is taken as at least gammaDotMin, p as at least
    max(pMin, 0), and nu is clipped to [nuMin, nuMax]: static zones get nuMax, regions
    without contact pressure (free surfaces, air) get nuMin.

Usage
    In transportProperties (or a phase dictionary of interFoam):
    \verbatim
    transportModel  ChialvoSunSundaresan;
    ChialvoSunSundaresanCoeffs
    {
        d           1e-3;   // particle diameter [m]
        rhoS        2500;   // solid density [kg/m3]
        k           7e7;    // contact stiffness k_n [N/m]
        rho         1500;   // bulk density [kg/m3]; default: the phase's rho
        mu          0.5;    // friction: constants of the paper's Tables I, II
        // or explicit constants (e.g. #include "granularRheologyCoeffs"):
        // phiC etaS alphaQS alphaInert alphaInt I0 alpha1 beta1
        // gammaHat0 alpha2 beta2 exponentQS exponentInt exponentInert
        softness    on;     // off: hard-particle law eta = etaHard(I)
        regularisation wellPosed; // or paper: the law exactly as published
        p           p;      // pressure field name
        nuMax       10;     // [m2/s]
        nuMin       0;      // [m2/s]
        gammaDotMin 1e-6;   // [1/s]
        pMin        0;      // [Pa] floor of the law's pressure (0: none)
        writeFields off;    // write I, gammaHat, eta, phi and regime
        pressureRelaxation 0.2; // (0, 1]: p seen by the law, relaxed per step
        normalStressRatio 1;    // (0.5, 2]: law at p_mean = p/r (1: p is p_mean)
    }
    \endverbatim

SourceFiles
    ChialvoSunSundaresan.C

\*---------------------------------------------------------------------------*/

#ifndef ChialvoSunSundaresan_H
#define ChialvoSunSundaresan_H

#include "viscosityModel.H"
#include "dimensionedScalar.H"
#include "volFields.H"

#include "localRheology.hpp"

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


    // Private Member Functions

        //- Read and check the coefficients dictionary
        void readCoeffs();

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
