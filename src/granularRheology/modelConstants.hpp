#ifndef GRANULAR_MODEL_CONSTANTS_HPP
#define GRANULAR_MODEL_CONSTANTS_HPP

namespace granular
{

// Every constant of the Chialvo-Sun-Sundaresan (2012) model. Member names are
// the entry names used in dictionaries and fit output. The defaults of the
// mu-independent constants are the paper's Table II; the mu-dependent ones
// (phiC, etaS, alphaQS) have no default: take them from tableII(mu) or a fit.
struct ModelConstants
{
    // mu-dependent (Tables I and II)
    double phiC;        // critical (jamming) volume fraction
    double etaS;        // yield stress ratio
    double alphaQS;     // quasi-static pressure coefficient

    // mu-independent (Table II)
    double alphaInert = 0.021;
    double alphaInt = 0.099;
    double I0 = 0.32;
    double alpha1 = 0.37;
    double beta1 = 1.5;
    double gammaHat0 = 0.1;
    double alpha2 = 0.2;        // alpha2 = 0 is the hard-particle (softness off) law
    double beta2 = 1.0;

    // Exponents of the pressure law, fixed by the paper for the linear
    // spring-dashpot contact: p_QS ~ |phi-phiC|^(2/3), p_Int ~ gammaHat^(1/2),
    // p_Inert ~ gammaHat^2/|phi-phiC|^2. A fit may free them.
    double exponentQS = 2.0 / 3.0;
    double exponentInt = 0.5;
    double exponentInert = 2.0;

    // Extension (issue 13, not in the paper): exponent n of the blend above
    // phiC, pHat = (pQS^n + pInt^n)^(1/n). n = 1 is the paper's additive blend
    // (the default; results bit-identical to it); n > 1 lets the larger term
    // dominate (n -> infinity: max(pQS, pInt)), so the quasi-static branch
    // carries the low rates above phiC. At phiC pQS = 0 and pHat = pInt for
    // every n, so the law stays continuous; below phiC it is unchanged.
    double blendExponent = 1.0;

    // Extension (issue 13, not in the paper): the dense inertial blend above
    // phiC. The rate-dependent part of the dense branch becomes
    //   pRate = (pInt^2 + w pQS pDense) / (pInt + w pQS),  pDense = alphaDense gammaHat^2,
    // with w = denseBlend in [0, 1]. w = 0 is the paper's pInt (the default;
    // results bit-identical to it). With w > 0 the intermediate term gives way
    // to a Bagnold-like dense term once the contact pressure pQS outweighs it
    // (our DEM's p above phiC barely rises with the rate at low rates and
    // roughly like gammaHat^2 towards 0.1). At phiC pQS = 0 and pHat = pInt
    // for every w; w <= 1 keeps pHat rising with phi at every rate (the
    // inverse, the model's solidFraction, is then unique). Not combined with
    // blendExponent != 1.
    double denseBlend = 0.0;
    double alphaDense = 0.0;
};

// Interparticle friction coefficients at which the paper tabulates phiC, etaS
// and alphaQS (Tables I and II).
constexpr int tableIISize = 5;
extern const double tableIIFriction[tableIISize];
extern const double tableIPhiC[tableIISize];
extern const double tableIIEtaS[tableIISize];
extern const double tableIIAlphaQS[tableIISize];

// The paper's constants for friction coefficient mu in [0, 1]. Between the
// tabulated mu the three mu-dependent constants are interpolated linearly
// (exact at the tabulated points; the paper gives no functional form).
// Throws InvalidParameter("mu") outside [0, 1].
ModelConstants tableII(double mu);

// The entry names of the constants, in declaration order, and access by name
// (for dictionaries and command lines). constantByName returns nullptr for an
// unknown name.
constexpr int modelConstantCount = 17;
extern const char* const modelConstantNames[modelConstantCount];
double* constantByName(ModelConstants& constants, const char* name);
double constantByName(const ModelConstants& constants, const char* name);  // throws for an unknown name

// Throws InvalidParameter naming the first constant outside its range.
void validate(const ModelConstants& constants);

}  // namespace granular

#endif
