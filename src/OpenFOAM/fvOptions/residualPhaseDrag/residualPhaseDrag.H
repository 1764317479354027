/*---------------------------------------------------------------------------*\
Class
    Foam::fv::residualPhaseDrag

Description
    A drag that exists only where a phase is (nearly) absent: in a phase's
    momentum equation of twoPhaseEulerFoam, the implicit source

        -c (U - U_c),   c = rho max(residualAlpha - alpha, 0)/deltaT,

    which brings the phase's velocity U to the continuous phase's U_c where
    alpha << residualAlpha within a time step, fades linearly to nothing at
    alpha = residualAlpha and leaves every cell with more of the phase alone.

    Why: a phase keeps a velocity in every cell, also where it has no mass.
    Grains in the air above a pile or beside a falling jet (ghost grains,
    alpha ~ 1e-60) fall at their terminal velocity relative to the air, and
    twoPhaseEulerFoam's relative Courant number (Max Ur Courant Number), the
    largest over all cells, is theirs: in the DEM silo's cases 3 m/s, against
    0.85 m/s where alpha > 1e-2 (validation/speedAgainstError). The option
    makes that number the grains' own. Ghost grains carry no mass, so no
    answer should depend on their velocity; what it changes is measured in
    validation/speedAgainstError.

Usage
    In system/fvOptions (or constant/fvOptions):
    \verbatim
    ghostGrains
    {
        type                residualPhaseDrag;  // from libgranularRheologyFoam
        fields              (U.particles);
        continuousVelocity  U.air;
        residualAlpha       1e-3;
    }
    \endverbatim

    Where the entries comprise:
    \table
        Property           | Description                                  | Required | Default value
        type               | residualPhaseDrag                            | yes      |
        fields             | the phase's velocity field (exactly one)     | yes      |
        continuousVelocity | the continuous phase's velocity field        | yes      |
        residualAlpha      | the phase fraction below which it acts, in (0, 0.1] | yes |
        active             | on/off switch of every fvOption              | no       | yes
    \endtable

    Only for phase momentum equations (twoPhaseEulerFoam); other solvers stop
    with an error. Keep residualAlpha far below the fractions that carry the
    answer: grains at alpha < residualAlpha lose their own velocity.

SourceFiles
    residualPhaseDrag.C

\*---------------------------------------------------------------------------*/

#ifndef residualPhaseDrag_H
#define residualPhaseDrag_H

#include "fvOption.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace fv
{

/*---------------------------------------------------------------------------*\
                      Class residualPhaseDrag Declaration
\*---------------------------------------------------------------------------*/

class residualPhaseDrag
:
    public option
{
    // Private data

        //- Name of the continuous phase's velocity
        word continuousVelocityName_;

        //- Phase fraction below which the drag acts
        scalar residualAlpha_;


public:

    //- Runtime type information
    TypeName("residualPhaseDrag");


    // Constructors

        //- Construct from explicit source name and mesh
        residualPhaseDrag
        (
            const word& sourceName,
            const word& modelType,
            const dictionary& dict,
            const fvMesh& mesh
        );


    //- Destructor
    virtual ~residualPhaseDrag() = default;


    // Member Functions

        //- Single-phase momentum equations: refused
        virtual void addSup(fvMatrix<vector>& eqn, const label fieldi);

        //- Mixture momentum equations: refused
        virtual void addSup
        (
            const volScalarField& rho,
            fvMatrix<vector>& eqn,
            const label fieldi
        );

        //- A phase's momentum equation: add -c (U - U_c)
        virtual void addSup
        (
            const volScalarField& alpha,
            const volScalarField& rho,
            fvMatrix<vector>& eqn,
            const label fieldi
        );

        //- Read source dictionary
        virtual bool read(const dictionary& dict);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace fv
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
