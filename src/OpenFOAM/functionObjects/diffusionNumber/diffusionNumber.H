/*---------------------------------------------------------------------------*\
Class
    Foam::functionObjects::diffusionNumberObject

Description
    Base of the function objects that act on the viscous diffusion number of
    the mesh and a kinematic viscosity field (entry 'nu': nu1 / nu2 for the
    phases of interFoam, nu for simpleFoam / pimpleFoam):
    diffusionNumberLimit (shortens the time step) and diffusionCorrectors
    (sets the number of pressure correctors). The diffusion number of a
    step dt is max over the faces of nu_f dt delta_f^-2, nu_f the larger of
    the two cells' viscosities, 1/delta_f the face delta coefficient.

SourceFiles
    diffusionNumber.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_diffusionNumberObject_H
#define functionObjects_diffusionNumberObject_H

#include "fvMeshFunctionObject.H"
#include "volFieldsFwd.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

class diffusionNumberObject
:
    public fvMeshFunctionObject
{
protected:

    // Protected data

        //- Name of the kinematic viscosity field (entry 'nu')
        word nuName_;


    // Protected Member Functions

        //- Whether the solver has registered the viscosity field yet
        bool hasViscosity() const;

        //- The viscosity field; a fatal error naming the entry if absent
        const volScalarField& viscosity() const;

        //- Largest nu_f*deltaCoeff_f^2 over the internal and processor
        //  faces [1/s]
        scalar maxDiffusionRate() const;


public:

    // Constructors

        diffusionNumberObject
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~diffusionNumberObject() = default;


    // Member Functions

        //- Read the 'nu' entry
        virtual bool read(const dictionary& dict);

        //- After the first step the field must exist: a wrong name stops here
        virtual bool execute();

        virtual bool write();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

#endif

// ************************************************************************* //
