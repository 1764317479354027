/*---------------------------------------------------------------------------*\
Class
    Foam::functionObjects::diffusionCorrectors

Description
    Sets the number of pressure correctors of the PIMPLE (or PISO) loop for
    the next time step from the largest viscous diffusion number of the step,
    D = max_f nu_f dt delta_f^-2 (see diffusionNumber.H):

        nCorrectors = ceil(coefficient * D^exponent),

    bounded by minCorrectors and maxCorrectors. The solvers reread
    nCorrectors from fvSolution's algorithm dictionary every time step, so
    the count follows the viscosity field as it grows or relaxes.

    Why: with the momentum predictor on, each corrector rebuilds H(U) from
    the latest velocity, and where nu dt/dx^2 >> 1 the momentum matrix is
    dominated by its viscous off-diagonal part, so the loop converges slowly
    and, with too few correctors, the error grows from step to step. Measured
    in interFoam on the silo tutorial (2.5 mm mesh, fixed dt = 2e-4 s) with
    a Newtonian grain phase: D = 32 needs 5 correctors (4 oscillates, 3 blows
    up), D = 320 needs 20 (14 oscillates), D = 3200 needs 85 (70 grows
    slowly), i.e. about 0.65 D^0.6; the defaults (0.8, 0.6) keep a margin of
    about 1.25. The granular silo needs fewer (nuMax 10: 30 correctors
    suffice). Cheaper than shortening the step (diffusionNumberLimit): the
    cost grows like D^0.6 instead of D.

Usage
    In system/controlDict:
    \verbatim
    functions
    {
        correctors
        {
            type            diffusionCorrectors;
            libs            ("libgranularRheologyFoam.so");
            nu              nu1;        // kinematic viscosity field
            coefficient     0.8;        // > 0 (default 0.8)
            exponent        0.6;        // in (0, 1] (default 0.6)
            minCorrectors   3;          // >= 1 (default: fvSolution's nCorrectors)
            maxCorrectors   500;        // >= minCorrectors (default 500)
            algorithm       PIMPLE;     // fvSolution dictionary (default PIMPLE)
            shearRateFraction 0;        // in [0, 1): only faces shearing at >= f max 2|D| count
            U               U;          // velocity field of shearRateFraction (default U)
        }
    }
    \endverbatim

SourceFiles
    diffusionCorrectors.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_diffusionCorrectors_H
#define functionObjects_diffusionCorrectors_H

#include "diffusionNumber.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

class diffusionCorrectors
:
    public diffusionNumberObject
{
    // Private data

        word algorithm_;
        scalar coefficient_;
        scalar exponent_;
        label minCorrectors_;
        label maxCorrectors_;

        //- Range of the counts set so far and the steps held at the maximum
        label fewest_;
        label most_;
        label nSaturated_;
        scalar lastDiffusionNumber_;


    // Private Member Functions

        //- The algorithm dictionary of fvSolution (fatal error if absent)
        dictionary& algorithmDict() const;

        //- Set nCorrectors for a step of length deltaT
        void setCorrectors(const scalar deltaT);


public:

    //- Runtime type information
    TypeName("diffusionCorrectors");


    // Constructors

        diffusionCorrectors
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );

        diffusionCorrectors(const diffusionCorrectors&) = delete;
        void operator=(const diffusionCorrectors&) = delete;


    //- Destructor
    virtual ~diffusionCorrectors() = default;


    // Member Functions

        virtual bool read(const dictionary& dict);

        //- After the solver has chosen the next step (adjustTimeStep yes)
        virtual bool adjustTimeStep();

        //- At the end of each step (for a fixed step)
        virtual bool execute();

        virtual bool write();

        virtual bool end();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

#endif

// ************************************************************************* //
