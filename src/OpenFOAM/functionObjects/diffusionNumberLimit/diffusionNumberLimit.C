#include "diffusionNumberLimit.H"
#include "diffusionNumber.H"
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

const Foam::volScalarField&
Foam::functionObjects::diffusionNumberLimit::viscosity() const
{
    return diffusionNumber::viscosity(mesh_, nuName_, typeName, name());
}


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
    const scalar rate = diffusionNumber::maxRate(mesh_, viscosity());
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
