/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "particleFile.H"
#include "inputChecks.H"
#include "IFstream.H"
#include "OFstream.H"
#include "IOobject.H"
#include "OSspecific.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::dictionary Foam::dem::particleFile::read
(
    const fileName& path,
    particleCloud& cloud
)
{
    IFstream is(path);
    if (!is.good())
    {
        FatalErrorInFunction
            << "Cannot open the initial particle file " << path << nl
            << "    Create it with createParticles, or write it by hand"
            << " (diameter, position; optional velocity, omega)"
            << exit(FatalError);
    }

    dictionary dict(is);
    dict.name() = path;

    const scalarList D
    (
        inputChecks::getList<scalarList>(dict, "diameter", "Diameters (m)")
    );
    const vectorField x
    (
        inputChecks::get<vectorField>(dict, "position", "Positions (m)")
    );
    const label n = D.size();

    auto checkSize = [&](const label size, const word& key)
    {
        if (size != n)
        {
            inputChecks::fatal
            (
                dict, key,
                "Entry '" + key + "' has " + Foam::name(size)
              + " values but 'diameter' has " + Foam::name(n)
            );
        }
    };
    checkSize(x.size(), "position");

    cloud.setSize(n);
    cloud.id = identity(n);
    forAll(D, i)
    {
        if (!(D[i] > 0))
        {
            inputChecks::fatal
            (
                dict, "diameter",
                "Particle " + Foam::name(i) + " has diameter "
              + Foam::name(D[i]) + ": every diameter must be > 0"
            );
        }
        cloud.radius[i] = 0.5*D[i];
    }
    cloud.x = x;

    if (dict.found("velocity"))
    {
        const vectorField v(dict.get<vectorField>("velocity"));
        checkSize(v.size(), "velocity");
        cloud.v = v;
    }
    if (dict.found("omega"))
    {
        const vectorField w(dict.get<vectorField>("omega"));
        checkSize(w.size(), "omega");
        cloud.omega = w;
    }

    return dict;
}


void Foam::dem::particleFile::write
(
    const fileName& path,
    const particleCloud& cloud,
    const string& note
)
{
    const label n = cloud.size();

    // In id order, whatever the current order
    labelList at(n, -1);
    forAll(cloud.id, i)
    {
        at[cloud.id[i]] = i;
    }
    scalarList D(n);
    vectorField x(n), v(n), w(n);
    forAll(at, k)
    {
        D[k] = 2*cloud.radius[at[k]];
        x[k] = cloud.x[at[k]];
        v[k] = cloud.v[at[k]];
        w[k] = cloud.omega[at[k]];
    }

    mkDir(path.path());
    OFstream os(path);
    os.precision(17);

    os  << "/*--------------------------------*- C++ -*----------------------------------*\\\n"
        << "  lbmDemFoam: initial particles";
    if (note.size())
    {
        os  << nl << "  " << note.c_str();
    }
    os  << nl
        << "\\*---------------------------------------------------------------------------*/"
        << nl;
    IOobject::writeDivider(os);
    os  << "FoamFile" << nl << "{" << nl
        << "    version     2.0;" << nl
        << "    format      ascii;" << nl
        << "    class       dictionary;" << nl
        << "    object      " << path.name() << ";" << nl
        << "}" << nl << nl;

    os.writeEntry("nParticles", n);
    os  << nl;
    os.writeEntry("diameter", D);
    os  << nl;
    os.writeEntry("position", x);
    os  << nl;
    os.writeEntry("velocity", v);
    os  << nl;
    os.writeEntry("omega", w);
    os  << nl;
    IOobject::writeEndDivider(os);

    if (!os.good())
    {
        FatalErrorInFunction
            << "Cannot write " << path << exit(FatalError);
    }
}


// ************************************************************************* //
