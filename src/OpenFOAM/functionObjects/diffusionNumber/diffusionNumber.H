/*---------------------------------------------------------------------------*\
Description
    The viscous diffusion number of a mesh and a kinematic viscosity field,
    shared by the function objects diffusionNumberLimit (which shortens the
    time step) and diffusionCorrectors (which sets the number of pressure
    correctors): max over the faces of nu_f dt delta_f^-2, nu_f the larger
    of the two cells' viscosities, 1/delta_f the face delta coefficient.

SourceFiles
    diffusionNumber.C
\*---------------------------------------------------------------------------*/

#ifndef diffusionNumber_H
#define diffusionNumber_H

#include "fvMesh.H"
#include "volFieldsFwd.H"

namespace Foam
{
namespace diffusionNumber
{

//- The viscosity field named by the function object's entry 'nu'; a fatal
//  error naming the entry and the registered fields if it is absent
const volScalarField& viscosity
(
    const fvMesh& mesh,
    const word& nuName,
    const word& functionObjectType,
    const word& functionObjectName
);

//- Largest nu_f*deltaCoeff_f^2 over the internal and processor faces [1/s]
scalar maxRate(const fvMesh& mesh, const volScalarField& nu);

} // End namespace diffusionNumber
} // End namespace Foam

#endif
