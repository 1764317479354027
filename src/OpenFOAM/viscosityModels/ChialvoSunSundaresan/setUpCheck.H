/*---------------------------------------------------------------------------*\
Class
    Foam::viscosityModels::setUpCheck

Description
    Warnings for solver set-ups that the stability matrix measured to fail
    with the ChialvoSunSundaresan model (validation/stability/record.md),
    printed by the model as one line each:

        ChialvoSunSundaresan: warning: <the risk>; <the fix>

    What it looks at: the algorithm dictionary of fvSolution (PIMPLE, PISO
    or SIMPLE: momentumPredictor), the relTol of the pressure solver
    (p_rgh, else the model's p), the library's fvOptions in the mesh's
    fv::options (fluxVelocity, active ones), the library's function objects
    of controlDict (diffusionCorrectors and its shearRateFraction,
    diffusionNumberLimit), and nuMax against the law at the pressure of the
    material (I_cap). Each rule, its condition and its evidence is in
    setUpCheck.C. With the model's nonLocal option it prints at every write
    time the scene's length L (the loaded region's extent along g, else
    its largest extent) over the cooperativity length xi at
    the mean stress ratio, and whether the non-local term matters (L/xi <
    40; setUpCheck.C).

    When: from the first time step on (the fvOptions and function objects
    exist then), at every call of the model's correct(). Comparing the
    settings costs a few dictionary look-ups; the rules run only when they
    changed (fvSolution, fvOptions and controlDict are re-read when modified
    with runTimeModifiable yes) or after the model reread its entries. A
    warning is printed when it starts to apply, so once per change, not
    every time step.

SourceFiles
    setUpCheck.C

\*---------------------------------------------------------------------------*/

#ifndef setUpCheck_H
#define setUpCheck_H

#include "volFields.H"
#include "HashSet.H"

#include <functional>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace viscosityModels
{

/*---------------------------------------------------------------------------*\
                         Class setUpCheck Declaration
\*---------------------------------------------------------------------------*/

class setUpCheck
{
public:

    //- What the check needs to know of the model
    struct law
    {
        //- regularisation paper (the ill-posed law)
        bool paper;

        //- Viscosity cap [m2/s]
        scalar nuMax;

        //- Bulk density [kg/m3]
        scalar rho;

        //- Name of the pressure field (entry p)
        word pName;

        //- The inertial number below which nuMax caps the law, at a
        //  pressure [Pa]
        std::function<scalar(scalar)> capInertialNumber;

        //- The non-local option (empty functions when off): the
        //  cooperativity length [m] and the stopping height [m] at a stress
        //  ratio, the mean stress ratio of the loaded cells; with
        //  restingAmplitude also the rest state's (at A_rest: its length
        //  and the height above which a layer at rest starts, h_start)
        std::function<scalar(scalar)> cooperativityLength;
        std::function<scalar(scalar)> stoppingHeight;
        std::function<scalar()> meanStressRatio;
        std::function<scalar(scalar)> restingCooperativityLength;
        std::function<scalar(scalar)> startingHeight;
    };


private:

    //- The solver settings the rules depend on
    struct settings
    {
        word algorithm;             // PIMPLE, PISO, SIMPLE or none
        bool predictor = false;     // momentumPredictor
        word pressure;              // the pressure solver's field
        scalar pressureRelTol = 0;  // its relTol
        bool fluxVelocity = false;
        bool diffusionCorrectors = false;
        scalar shearRateFraction = 0;  // of diffusionCorrectors
        bool diffusionNumberLimit = false;
        bool pressureKnown = false;    // the material's mean pressure found

        bool operator==(const settings& s) const;
    };


    // Private data

        const volVectorField& U_;

        //- Name of the phase fraction of the model's phase (interFoam), by
        //  which the mean pressure is weighted if it exists
        word alphaName_;

        //- The settings of the last check, and whether there was one
        settings last_;
        bool checked_;

        //- The material's pressure [Pa] (0: not yet known)
        scalar meanPressure_;

        //- Keys of the warnings that applied at the last check
        wordHashSet applying_;

        //- The time index of the last report of the scene's length over
        //  xi (non-local option)
        label nonLocalReportIndex_;


    // Private Member Functions

        //- The settings as they are now, for a model with pressure pName
        settings current(const word& pName) const;

        //- The material's pressure: the larger of the mean of p > 0 over
        //  the cells, weighted by volume and phase fraction, and the weight
        //  rho |g| H/2 of its height along g (0 if neither is known)
        scalar representativePressure
        (
            const volScalarField& p,
            const scalar rho
        ) const;

        //- The extent of the loaded cells (p > 0, alpha >= 0.5 if the
        //  phase has a fraction) along g, else their
        //  largest extent over the mesh's solution directions [m]
        scalar sceneLength(const volScalarField& p, word& along) const;

        //- The extent [m] along the unit vector e of the material's cells
        //  (alpha >= 0.5 if the phase has a fraction), with p > 0 if p is
        //  given; below 0 if there are none
        scalar materialExtent(const vector& e, const volScalarField* p) const;

        //- The number of directions in which the cells' centres differ
        //  (1: a column or a 1-D layer)
        label resolvedDirections() const;

        //- Print the scene's length over the cooperativity length
        void reportNonLocal(const law& model, const volScalarField& p) const;


public:

    // Constructors

        //- For the model of a phase (viscosityProperties' dictionary name:
        //  its phase fraction is alpha.<phase> if there is one)
        setUpCheck(const volVectorField& U, const word& phaseName);


    // Member Functions

        //- The model's entries changed (read): check again, warn again
        void reset();

        //- Check the set-up (every correct(); cheap unless something
        //  changed) with the solver's pressure p [Pa]
        void check(const law& model, const volScalarField& p);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace viscosityModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
