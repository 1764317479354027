/*---------------------------------------------------------------------------*\
    Reading the granular law's entries. See granularEntries.H.
\*---------------------------------------------------------------------------*/

#include "granularEntries.H"
#include "Switch.H"
#include "OStringStream.H"
#include "DynamicList.H"

#include "modelConstants.hpp"
#include "stressRatioLaw.hpp"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::granularEntries::required
(
    const dictionary& dict,
    const word& name,
    const dimensionSet& dims,
    const char* meaning
)
{
    if (!dict.found(name))
    {
        FatalIOErrorInFunction(dict)
            << "Missing entry '" << name << "': " << meaning << nl
            << exit(FatalIOError);
    }
    return dimensionedScalar(name, dims, dict).value();
}


Foam::scalar Foam::granularEntries::optional
(
    const dictionary& dict,
    const word& name,
    const dimensionSet& dims,
    scalar deflt
)
{
    return dict.found(name) ? dimensionedScalar(name, dims, dict).value() : deflt;
}


Foam::word Foam::granularEntries::choice
(
    const dictionary& dict,
    const word& name,
    const wordList& allowed,
    const char* meaning
)
{
    const word value = dict.getOrDefault<word>(name, allowed.first());
    if (!allowed.found(value))
    {
        // "the allowed values are a (the default), b and c"
        OStringStream values;
        forAll(allowed, i)
        {
            values
                << (i == 0 ? "" : (i + 1 == allowed.size() ? " and " : ", "))
                << allowed[i] << (i == 0 ? " (the default)" : "");
        }
        FatalIOErrorInFunction(dict)
            << "Entry '" << name << "' = " << value << " is not allowed:"
            << " the allowed values are " << values.str().c_str() << ": "
            << meaning << nl
            << exit(FatalIOError);
    }
    return value;
}


granular::Material Foam::granularEntries::material(const dictionary& dict)
{
    granular::Material m;
    m.diameter = required(dict, "d", dimLength, "particle diameter [m], > 0");
    m.solidDensity =
        required(dict, "rhoS", dimDensity, "solid density [kg/m3], > 0");
    m.stiffness =
        required(dict, "k", dimMass/sqr(dimTime), "contact stiffness [N/m], > 0");
    check(dict, [&]{ granular::validate(m); });
    return m;
}


granular::ModelConstants Foam::granularEntries::constants
(
    const dictionary& dict
)
{
    granular::ModelConstants c;
    if (dict.found("mu"))
    {
        const scalar mu = dict.get<scalar>("mu");
        check(dict, [&]{ c = granular::tableII(mu); });
    }
    else
    {
        const char* why =
            "give the friction coefficient 'mu' in [0, 1] (constants of the"
            " paper's Tables I and II) or the constants explicitly";
        c.phiC = required(dict, "phiC", dimless, why);
        c.etaS = required(dict, "etaS", dimless, why);
        c.alphaQS = required(dict, "alphaQS", dimless, why);
    }

    // Any constant given explicitly overrides the table (e.g. a fitted set).
    for (const char* name : granular::modelConstantNames)
    {
        dict.readIfPresent(name, *granular::constantByName(c, name));
    }
    if (!dict.getOrDefault<Switch>("softness", true))
    {
        c.alpha2 = 0;  // the hard-particle law
    }
    check(dict, [&]{ granular::validate(c); });
    return c;
}


bool Foam::granularEntries::wellPosed
(
    const dictionary& dict,
    const granular::ModelConstants& constants,
    granular::WellPosedForm& form
)
{
    const bool wellPosed =
        choice
        (
            dict, "regularisation", {"wellPosed", "paper"},
            "the well-posed form of the law or the law exactly as published"
        ) == "wellPosed";
    if (wellPosed)
    {
        check(dict, [&]{ form = granular::wellPosedForm(constants); });
    }
    return wellPosed;
}


void Foam::granularEntries::checkKnown
(
    const dictionary& dict,
    const wordList& others
)
{
    DynamicList<word> known({"d", "rhoS", "k", "mu"});
    for (const char* name : granular::modelConstantNames)
    {
        known.append(name);
    }
    known.append(others);
    checkOnly(dict, known);
}


void Foam::granularEntries::checkOnly
(
    const dictionary& dict,
    const wordList& known
)
{
    for (const entry& e : dict)
    {
        if (!known.found(e.keyword()))
        {
            FatalIOErrorInFunction(dict)
                << "Unknown entry '" << e.keyword() << "' in "
                << dict.dictName() << ": the entries of " << dict.dictName()
                << " are";
            for (const word& name : known)
            {
                FatalIOError<< ' ' << name;
            }
            FatalIOError<< nl << exit(FatalIOError);
        }
    }
}


void Foam::granularEntries::reportConstants
(
    Ostream& os,
    const granular::ModelConstants& c
)
{
    os  << "    phiC " << c.phiC << ", etaS " << c.etaS << ", alphaQS "
        << c.alphaQS << ", alphaInert " << c.alphaInert << ", alphaInt "
        << c.alphaInt << nl
        << "    I0 " << c.I0 << ", alpha1 " << c.alpha1 << ", beta1 "
        << c.beta1 << ", gammaHat0 " << c.gammaHat0 << ", alpha2 "
        << c.alpha2 << (c.alpha2 == 0 ? " (softness off)" : "")
        << ", beta2 " << c.beta2 << nl
        << "    exponentQS " << c.exponentQS << ", exponentInt "
        << c.exponentInt << ", exponentInert " << c.exponentInert << nl;
    if (c.denseBlend > 0)
    {
        os  << "    pressure law above phiC: pQS + (pInt^2 + w pQS pDense)"
            << "/(pInt + w pQS), pDense = alphaDense gammaHat^2, denseBlend w "
            << c.denseBlend << ", alphaDense " << c.alphaDense
            << " (extension, not the paper's)" << nl;
    }
    else if (c.blendExponent == 1)
    {
        os  << "    pressure law above phiC: pQS + pInt (the paper's)" << nl;
    }
    else
    {
        os  << "    pressure law above phiC: (pQS^n + pInt^n)^(1/n), blendExponent "
            << c.blendExponent << " (extension, not the paper's)" << nl;
    }
}


// ************************************************************************* //
