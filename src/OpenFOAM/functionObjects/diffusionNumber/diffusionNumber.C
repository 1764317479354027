#include "diffusionNumber.H"
#include "volFields.H"
#include "surfaceFields.H"

const Foam::volScalarField& Foam::diffusionNumber::viscosity
(
    const fvMesh& mesh,
    const word& nuName,
    const word& functionObjectType,
    const word& functionObjectName
)
{
    const volScalarField* nuPtr = mesh.findObject<volScalarField>(nuName);
    if (!nuPtr)
    {
        FatalErrorInFunction
            << functionObjectType << " " << functionObjectName
            << ": no viscosity field '" << nuName << "' (entry 'nu');"
            << " registered volScalarFields: "
            << mesh.sortedNames<volScalarField>() << exit(FatalError);
    }
    return *nuPtr;
}


Foam::scalar Foam::diffusionNumber::maxRate
(
    const fvMesh& mesh,
    const volScalarField& nuField
)
{
    const scalarField& nu = nuField.primitiveField();
    const labelUList& owner = mesh.owner();
    const labelUList& neighbour = mesh.neighbour();
    const scalarField& deltaCoeffs = mesh.deltaCoeffs().primitiveField();

    scalar rate = 0;
    forAll(owner, facei)
    {
        const scalar nuFace = max(nu[owner[facei]], nu[neighbour[facei]]);
        rate = max(rate, nuFace*sqr(deltaCoeffs[facei]));
    }
    // Faces between processors count once from each side: as internal faces.
    const volScalarField::Boundary& nuBf = nuField.boundaryField();
    forAll(nuBf, patchi)
    {
        if (nuBf[patchi].coupled())
        {
            const scalarField nuNbr(nuBf[patchi].patchNeighbourField());
            const scalarField nuOwn(nuBf[patchi].patchInternalField());
            const scalarField& dc = mesh.deltaCoeffs().boundaryField()[patchi];
            forAll(dc, i)
            {
                rate = max(rate, max(nuOwn[i], nuNbr[i])*sqr(dc[i]));
            }
        }
    }
    return returnReduce(rate, maxOp<scalar>());
}
