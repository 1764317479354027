#include "diffusionNumber.H"
#include "volFields.H"
#include "surfaceFields.H"

// * * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * //

bool Foam::functionObjects::diffusionNumberObject::hasViscosity() const
{
    return mesh_.foundObject<volScalarField>(nuName_);
}


const Foam::volScalarField&
Foam::functionObjects::diffusionNumberObject::viscosity() const
{
    const volScalarField* nuPtr = mesh_.findObject<volScalarField>(nuName_);
    if (!nuPtr)
    {
        FatalErrorInFunction
            << type() << " " << name() << ": no viscosity field '" << nuName_
            << "' (entry 'nu'); registered volScalarFields: "
            << mesh_.sortedNames<volScalarField>() << exit(FatalError);
    }
    return *nuPtr;
}


Foam::scalar Foam::functionObjects::diffusionNumberObject::maxDiffusionRate() const
{
    const volScalarField& nuField = viscosity();
    const scalarField& nu = nuField.primitiveField();
    const labelUList& owner = mesh_.owner();
    const labelUList& neighbour = mesh_.neighbour();
    const scalarField& deltaCoeffs = mesh_.deltaCoeffs().primitiveField();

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
            const scalarField& dc = mesh_.deltaCoeffs().boundaryField()[patchi];
            forAll(dc, i)
            {
                rate = max(rate, max(nuOwn[i], nuNbr[i])*sqr(dc[i]));
            }
        }
    }
    return returnReduce(rate, maxOp<scalar>());
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::diffusionNumberObject::diffusionNumberObject
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    nuName_()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::diffusionNumberObject::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    nuName_ = dict.get<word>("nu");
    return true;
}


bool Foam::functionObjects::diffusionNumberObject::execute()
{
    viscosity();
    return true;
}


bool Foam::functionObjects::diffusionNumberObject::write()
{
    return true;
}


// ************************************************************************* //
