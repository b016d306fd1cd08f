/*---------------------------------------------------------------------------*\
  lbmDemFoam: refusals of bad input, each naming the file and the key; the
  time step rules
\*---------------------------------------------------------------------------*/

#include "demTestTools.H"
#include "error.H"
#include <gtest/gtest.h>
#include <sstream>

using namespace Foam;

namespace
{

const std::string box =
    "rho 1165; L (1e-3 1e-3 1e-3); periodic (x y);"
    " walls { bottom { face zMin; } top { face zMax; U (1 0 0); } }";

std::string withModel(const std::string& model, const std::string& extra = "")
{
    return box + " contactModel { " + model + " }" + extra;
}

const std::string good = "type linear; kn 1000; restitution 0.7; mu 0.5;";


// The error thrown by f names the file and the key
template<class F>
void expectRefusal(F f, const std::string& key, const std::string& file)
{
    try
    {
        f();
        ADD_FAILURE() << "no error for bad '" << key << "'";
    }
    catch (const Foam::error& e)
    {
        const std::string msg(e.message());
        std::string where(msg);
        if (const auto* io = dynamic_cast<const Foam::IOerror*>(&e))
        {
            where += " " + io->ioFileName();
        }
        EXPECT_NE(msg.find(key), std::string::npos)
            << "message does not name '" << key << "': " << msg;
        EXPECT_NE(where.find(file), std::string::npos)
            << "error does not name the file " << file << ": " << where;
    }
}


void addParticle(demTest::system& sys, const vector& x, const double D)
{
    dem::particleCloud& c = sys.cloud();
    c.setSize(1);
    c.id = identity(1);
    c.radius = D/2;
    c.x[0] = x;
}

} // End anonymous namespace


TEST(BadInput, NegativeStiffness)
{
    expectRefusal
    (
        [] { demTest::system s(withModel("type linear; kn -1000; restitution 0.7; mu 0.5;")); },
        "kn", "particlesProperties"
    );
    expectRefusal
    (
        [] { demTest::system s(withModel("type linear; kn 1000; kt -1; restitution 0.7; mu 0.5;")); },
        "kt", "particlesProperties"
    );
    expectRefusal
    (
        [] { demTest::system s(withModel("type hertzMindlin; E -1e9; nu 0.3; restitution 0.7; mu 0.5; impactVelocity 1;")); },
        "E", "particlesProperties"
    );
}


TEST(BadInput, RestitutionOutsideZeroOne)
{
    for (const char* e : {"0", "-0.2", "1.5"})
    {
        expectRefusal
        (
            [&] { demTest::system s(withModel(std::string("type linear; kn 1000; restitution ") + e + "; mu 0.5;")); },
            "restitution", "particlesProperties"
        );
    }
    // e = 1 is allowed (no damping)
    EXPECT_NO_THROW(demTest::system s(withModel("type linear; kn 1000; restitution 1; mu 0.5;")));

    // Per-wall override checked too
    expectRefusal
    (
        [] { demTest::system s(box + " contactModel { " + good + " wallContact { top { restitution 2; } } }"); },
        "restitution", "particlesProperties"
    );
}


TEST(BadInput, DampingGivenTwiceOrNotAtAll)
{
    expectRefusal
    (
        [] { demTest::system s(withModel("type linear; kn 1000; restitution 0.7; gammaN 1e4; mu 0.5;")); },
        "gammaN", "particlesProperties"
    );
    expectRefusal
    (
        [] { demTest::system s(withModel("type linear; kn 1000; mu 0.5;")); },
        "restitution", "particlesProperties"
    );
}


TEST(BadInput, UnknownModelAndMissingFace)
{
    expectRefusal
    (
        [] { demTest::system s(withModel("type springy; kn 1000;")); },
        "springy", "particlesProperties"
    );
    expectRefusal
    (
        [] { demTest::system s("rho 1165; L (1e-3 1e-3 1e-3); periodic (x y); contactModel { type linear; kn 1000; restitution 0.7; mu 0.5; }"); },
        "zMin", "particlesProperties"
    );
    expectRefusal
    (
        [] { demTest::system s("rho 1165; L (1e-3 1e-3 1e-3); periodic (x y); walls { bottom { face zMin; } top { face zMax; U (0 0 1); } } contactModel { type linear; kn 1000; restitution 0.7; mu 0.5; }"); },
        "U", "particlesProperties"
    );
}


TEST(BadInput, ParticleOverlappingWallAtStart)
{
    const dictionary file(demTest::dictFrom("position 1((0 0 0));", "0/particles/initial"));

    demTest::system ok(withModel(good));
    addParticle(ok, vector(5e-4, 5e-4, 0.5e-4), 1e-4);
    EXPECT_NO_THROW(ok().checkWalls(file));

    demTest::system bad(withModel(good));
    addParticle(bad, vector(5e-4, 5e-4, 0.45e-4), 1e-4);
    expectRefusal([&] { bad().checkWalls(file); }, "position", "0/particles/initial");

    demTest::system badTop(withModel(good));
    addParticle(badTop, vector(5e-4, 5e-4, 1e-3 - 0.4e-4), 1e-4);
    expectRefusal([&] { badTop().checkWalls(file); }, "top", "0/particles/initial");
}


TEST(BadInput, WallContactOfNoWall)
{
    // Overrides for a wall the box does not have are refused, with the walls
    expectRefusal
    (
        [] { demTest::system s(box + " contactModel { " + good + " wallContact { lid { mu 0.2; } } }"); },
        "lid", "particlesProperties"
    );
    expectRefusal
    (
        [] { demTest::system s(box + " contactModel { " + good + " wallContact { lid { mu 0.2; } } }"); },
        "(bottom top)", "particlesProperties"
    );
}


TEST(TimeStep, FromStiffestContactAndRefusedAboveTenth)
{
    // A stiffer wall sets the step
    demTest::system sys
    (
        box + " contactModel { " + good + " wallContact { top { kn 20000; } } }"
      + " stepsPerContact 40;"
    );
    dem::particleCloud& c = sys.cloud();
    c.setSize(2);
    c.id = identity(2);
    c.radius[0] = 0.4e-4;
    c.radius[1] = 0.5e-4;
    c.x[0] = vector(2e-4, 5e-4, 5e-4);
    c.x[1] = vector(8e-4, 5e-4, 5e-4);
    sys().initialise();

    const double m = demTest::sphereMass(1165, 0.8e-4);
    const double zeta = dem::dampingRatio(0.7);
    const double tcWall = constant::mathematical::pi
       /std::sqrt(20000/m*(1 - zeta*zeta));
    EXPECT_NEAR(sys().contactTime(), tcWall, 1e-12*tcWall);
    EXPECT_EQ(sys().stiffestContact(), "particle-wall_top");
    EXPECT_NEAR(sys().deltaT(), tcWall/40, 1e-12*tcWall);

    // deltaT above t_c/10 is refused with t_c in the message
    std::ostringstream os;
    os  << withModel(good) << " deltaT " << 0.2*tcWall*std::sqrt(20.0) << ";";
    demTest::system big(os.str());
    big.cloud() = c;
    expectRefusal([&] { big().initialise(); }, "t_c", "particlesProperties");
    expectRefusal([&] { big().initialise(); }, "deltaT", "particlesProperties");

    expectRefusal
    (
        [&] { demTest::system s(withModel(good, " stepsPerContact 5;")); s.cloud() = c; s().initialise(); },
        "stepsPerContact", "particlesProperties"
    );
}


// ************************************************************************* //
