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


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::diffusionNumberLimit::diffusionNumberLimit
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    diffusionNumberObject(name, runTime, dict),
    maxDiffusionNumber_(0),
    nLimited_(0)
{
    read(dict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::diffusionNumberLimit::read(const dictionary& dict)
{
    diffusionNumberObject::read(dict);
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
    if (!hasViscosity())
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


bool Foam::functionObjects::diffusionNumberLimit::end()
{
    Info<< "diffusionNumberLimit " << name() << ": " << nLimited_
        << " time steps shortened to diffusion number "
        << maxDiffusionNumber_ << endl;
    return true;
}


// ************************************************************************* //
