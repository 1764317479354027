/*---------------------------------------------------------------------------*\
Namespace
    Foam::granularEntries

Description
    Reading the granular law's entries from a dictionary, for every model of
    the library (the viscosity model and the particle-phase stress model
    read the same entries the same way). A missing entry stops the solver
    with a FatalIOError naming it and saying what it means; an entry outside
    its range with one naming it and the allowed range (the core's
    InvalidParameter translated).

SourceFiles
    granularEntries.C

\*---------------------------------------------------------------------------*/

#ifndef granularEntries_H
#define granularEntries_H

#include "dictionary.H"
#include "dimensionedScalar.H"

#include "invalidParameter.hpp"
#include "localRheology.hpp"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace granularEntries
{

//- Run a check of the core; report its InvalidParameter as an IO error
//  that names the entry, the dictionary's file and the allowed range.
template<class Check>
void check(const dictionary& dict, const Check& coreCheck)
{
    try
    {
        coreCheck();
    }
    catch (const granular::InvalidParameter& e)
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << e.name().c_str() << "' = " << e.value()
            << " is out of range: the allowed range is "
            << e.allowedRange().c_str() << nl
            << exit(FatalIOError);
    }
}

//- A required entry, with or without dimensions ("d 1e-3;" or
//  "d [0 1 0 0 0] 1e-3;")
scalar required
(
    const dictionary& dict,
    const word& name,
    const dimensionSet& dims,
    const char* meaning
);

//- An optional entry, with or without dimensions
scalar optional
(
    const dictionary& dict,
    const word& name,
    const dimensionSet& dims,
    scalar deflt
);

//- A word entry with a default that must be one of the allowed values
word choice
(
    const dictionary& dict,
    const word& name,
    const wordList& allowed,
    const char* meaning
);

//- The grains: d, rhoS, k
granular::Material material(const dictionary& dict);

//- The law's constants: the paper's Tables I, II at 'mu', or phiC, etaS,
//  alphaQS given explicitly; any constant given overrides (a fitted set);
//  'softness off' gives the hard-particle law
granular::ModelConstants constants(const dictionary& dict);

//- 'regularisation wellPosed' (default): true and the form in 'form';
//  'regularisation paper': false
bool wellPosed
(
    const dictionary& dict,
    const granular::ModelConstants& constants,
    granular::WellPosedForm& form
);

//- Stop with an error listing the allowed entries if the dictionary has
//  an entry that is neither the grains' (d rhoS k), the law's (mu and the
//  constants' names) nor one of 'others': a misspelt entry would otherwise
//  be ignored without a word
void checkKnown(const dictionary& dict, const wordList& others);

//- Stop with an error listing the allowed entries if the dictionary has
//  an entry that is not one of 'known' (a sub-dictionary of its own
//  entries, such as the model's nonLocal)
void checkOnly(const dictionary& dict, const wordList& known);

//- Print the law's constants and its pressure blend (start-up report)
void reportConstants(Ostream& os, const granular::ModelConstants& constants);

} // End namespace granularEntries
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
