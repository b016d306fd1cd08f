/*---------------------------------------------------------------------------*\
  lbmDemFoam: helpers of the libDEM unit tests
\*---------------------------------------------------------------------------*/

#ifndef demTestTools_H
#define demTestTools_H

#include "demSolver.H"
#include "IStringStream.H"
#include "mathematicalConstants.H"
#include <memory>
#include <string>

namespace demTest
{

using namespace Foam;

//- A dictionary from text, named like the case file (for the messages)
inline dictionary dictFrom
(
    const std::string& text,
    const fileName& name = "constant/particlesProperties"
)
{
    // Sub-dictionaries take their names (file.sub.sub) from the stream
    IStringStream is(text);
    is.name() = name;
    dictionary dict(is);
    dict.name() = name;
    return dict;
}

//- A solver and the dictionary it reads (which must outlive it); the
//  text holds the box entries too (L, periodic, walls)
struct system
{
    dictionary dict;
    std::unique_ptr<dem::demSolver> solver;

    explicit system(const std::string& text)
    :
        dict(dictFrom(text)),
        solver(new dem::demSolver(dict, boxDomain(dict)))
    {}

    dem::demSolver& operator()() { return *solver; }
    dem::particleCloud& cloud() { return solver->cloud(); }
};

//- Mass of a sphere
inline scalar sphereMass(const scalar rho, const scalar D)
{
    return rho*constant::mathematical::pi/6*D*D*D;
}

} // End namespace demTest

#endif

// ************************************************************************* //
