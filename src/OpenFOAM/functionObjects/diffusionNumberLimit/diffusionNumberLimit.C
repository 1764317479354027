#include "diffusionNumberLimit.H"
#include "volFields.H"
#include "surfaceFields.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(diffusionNumberLimit, 0);
    addToRunTimeSelectionTable(functionObject, diffusionNumberLimit, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

const Foam::volScalarField& Foam::functionObjects::diffusionNumberLimit::viscosity() const
{
    const volScalarField* nuPtr = mesh_.findObject<volScalarField>(nuName_);
    if (!nuPtr)
    {
        FatalErrorInFunction
            << "diffusionNumberLimit " << name() << ": no viscosity field '"
            << nuName_ << "' (entry 'nu'); registered volScalarFields: "
            << mesh_.sortedNames<volScalarField>() << exit(FatalError);
    }
    return *nuPtr;
}


Foam::scalar Foam::functionObjects::diffusionNumberLimit::maxDiffusionRate() const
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

Foam::functionObjects::diffusionNumberLimit::diffusionNumberLimit
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    nuName_(),
    maxDiffusionNumber_(0),
    nLimited_(0)
{
    read(dict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::diffusionNumberLimit::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    nuName_ = dict.get<word>("nu");
    maxDiffusionNumber_ = dict.get<scalar>("maxDiffusionNumber");
    if (!(maxDiffusionNumber_ > 0))
    {
        FatalIOErrorInFunction(dict)
            << "diffusionNumberLimit " << name() << ": maxDiffusionNumber = "
            << maxDiffusionNumber_ << " is out of range: it must be > 0"
            << exit(FatalIOError);
    }
    if (!time_.controlDict().lookupOrDefault<Switch>("adjustTimeStep", false))
    {
        WarningInFunction
            << "diffusionNumberLimit " << name() << ": adjustTimeStep is off in"
            << " controlDict, so the time step is not limited" << endl;
    }
    return true;
}


bool Foam::functionObjects::diffusionNumberLimit::adjustTimeStep()
{
    if (!mesh_.foundObject<volScalarField>(nuName_))
    {
        return true;  // before the solver has built its transport models (checked in execute)
    }
    const scalar rate = maxDiffusionRate();
    if (rate > 0)
    {
        const scalar deltaTMax = maxDiffusionNumber_/rate;
        if (time_.deltaTValue() > deltaTMax)
        {
            const_cast<Time&>(time_).setDeltaT(deltaTMax, false);
            ++nLimited_;
        }
    }
    return true;
}


bool Foam::functionObjects::diffusionNumberLimit::execute()
{
    viscosity();  // after the first step the field must exist: a wrong name stops here
    return true;
}


bool Foam::functionObjects::diffusionNumberLimit::write()
{
    return true;
}


bool Foam::functionObjects::diffusionNumberLimit::end()
{
    Info<< "diffusionNumberLimit " << name() << ": " << nLimited_
        << " time steps shortened to diffusion number "
        << maxDiffusionNumber_ << endl;
    return true;
}


// ************************************************************************* //
