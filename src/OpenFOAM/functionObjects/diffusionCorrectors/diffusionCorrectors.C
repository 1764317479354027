#include "diffusionCorrectors.H"
#include "volFields.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(diffusionCorrectors, 0);
    addToRunTimeSelectionTable(functionObject, diffusionCorrectors, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::dictionary& Foam::functionObjects::diffusionCorrectors::algorithmDict() const
{
    const dictionary& solution = mesh_.solutionDict();
    if (!solution.isDict(algorithm_))
    {
        FatalErrorInFunction
            << typeName << " " << name() << ": fvSolution has no dictionary '"
            << algorithm_ << "' (entry 'algorithm'); its dictionaries: "
            << solution.toc() << exit(FatalError);
    }
    // The solvers reread their controls from this dictionary every step;
    // it is the mesh's own copy of fvSolution, changed in memory only.
    return const_cast<dictionary&>(solution.subDict(algorithm_));
}


void Foam::functionObjects::diffusionCorrectors::setCorrectors(const scalar deltaT)
{
    if (!hasViscosity())
    {
        return;  // before the solver has built its transport models (checked in execute)
    }
    lastDiffusionNumber_ = maxDiffusionRate()*deltaT;
    const scalar wanted = coefficient_*pow(lastDiffusionNumber_, exponent_);
    label n = minCorrectors_;
    if (wanted > n)
    {
        n = wanted < maxCorrectors_ ? label(ceil(wanted)) : maxCorrectors_;
    }
    if (wanted > maxCorrectors_)
    {
        ++nSaturated_;
    }
    algorithmDict().set("nCorrectors", n);
    fewest_ = fewest_ < 0 ? n : min(fewest_, n);
    most_ = max(most_, n);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::diffusionCorrectors::diffusionCorrectors
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    diffusionNumberObject(name, runTime, dict),
    algorithm_("PIMPLE"),
    coefficient_(0.8),
    exponent_(0.6),
    minCorrectors_(1),
    maxCorrectors_(500),
    fewest_(-1),
    most_(0),
    nSaturated_(0),
    lastDiffusionNumber_(0)
{
    read(dict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::diffusionCorrectors::read(const dictionary& dict)
{
    diffusionNumberObject::read(dict);
    algorithm_ = dict.lookupOrDefault<word>("algorithm", "PIMPLE");
    if (!mesh_.solutionDict().isDict(algorithm_))
    {
        // An IOerror: the function object list would only warn about an error
        FatalIOErrorInFunction(dict)
            << typeName << " " << name() << ": fvSolution has no dictionary '"
            << algorithm_ << "' (entry 'algorithm'); its dictionaries: "
            << mesh_.solutionDict().toc() << exit(FatalIOError);
    }
    coefficient_ = dict.lookupOrDefault<scalar>("coefficient", 0.8);
    exponent_ = dict.lookupOrDefault<scalar>("exponent", 0.6);
    minCorrectors_ = dict.lookupOrDefault<label>
    (
        "minCorrectors",
        algorithmDict().lookupOrDefault<label>("nCorrectors", 1)
    );
    maxCorrectors_ = dict.lookupOrDefault<label>("maxCorrectors", 500);

    auto outOfRange = [&](const char* entry, const scalar value, const char* range)
    {
        FatalIOErrorInFunction(dict)
            << typeName << " " << name() << ": " << entry << " = " << value
            << " is out of range: it must be " << range << exit(FatalIOError);
    };
    if (!(coefficient_ > 0))
    {
        outOfRange("coefficient", coefficient_, "> 0");
    }
    if (!(exponent_ > 0 && exponent_ <= 1))
    {
        outOfRange("exponent", exponent_, "in (0, 1]");
    }
    if (minCorrectors_ < 1)
    {
        outOfRange("minCorrectors", minCorrectors_, ">= 1");
    }
    if (maxCorrectors_ < minCorrectors_)
    {
        outOfRange("maxCorrectors", maxCorrectors_, ">= minCorrectors");
    }
    return true;
}


bool Foam::functionObjects::diffusionCorrectors::adjustTimeStep()
{
    setCorrectors(time_.deltaTValue());
    return true;
}


bool Foam::functionObjects::diffusionCorrectors::execute()
{
    diffusionNumberObject::execute();
    setCorrectors(time_.deltaTValue());
    return true;
}


bool Foam::functionObjects::diffusionCorrectors::write()
{
    Info<< typeName << " " << name() << ": diffusion number "
        << lastDiffusionNumber_ << ", nCorrectors "
        << algorithmDict().get<label>("nCorrectors") << endl;
    return true;
}


bool Foam::functionObjects::diffusionCorrectors::end()
{
    Info<< typeName << " " << name() << ": nCorrectors set between "
        << fewest_ << " and " << most_;
    if (nSaturated_)
    {
        Info<< "; held at maxCorrectors = " << maxCorrectors_ << " in "
            << nSaturated_ << " settings (more were wanted)";
    }
    Info<< endl;
    return true;
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //
