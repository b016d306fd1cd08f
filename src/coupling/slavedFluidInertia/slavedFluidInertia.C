/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "slavedFluidInertia.H"
#include "binaryState.H"
#include "Map.H"
#include "ListOps.H"
#include "SubList.H"
#include <vector>

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::coupling::slavedFluidInertia::attach(dem::particleCloud& c)
{
    scalars_ = c.carryScalars(2);
    vectors_ = c.carryVectors(4);
}


void Foam::coupling::slavedFluidInertia::beforeParticles
(
    dem::particleCloud& c,
    const label nOwn,
    const scalarField& volume,
    const scalarField& moment,
    const scalar rhoF,
    const scalar dx,
    const scalar dt,
    vectorField& force,
    vectorField& torque,
    scalarField& addedMass,
    scalarField& addedInertia
) const
{
    scalarField& Mc = carried(c, M);
    scalarField& Jc = carried(c, J);
    vectorField& v0c = carried(c, v0);
    vectorField& omega0c = carried(c, omega0);
    const vectorField& Pc = carried(c, P);
    const vectorField& Lc = carried(c, L);
    addedMass.setSize(nOwn);
    addedInertia.setSize(nOwn);

    const scalar dx3 = dx*dx*dx;
    for (label i = 0; i < nOwn; ++i)
    {
        force[i] += Pc[i]/dt;
        torque[i] += Lc[i]/dt;

        addedMass[i] = Mc[i] = rhoF*volume[i]*dx3;
        addedInertia[i] = Jc[i] = 2.0/3.0*rhoF*moment[i]*dx3*dx*dx;
        v0c[i] = c.v[i];
        omega0c[i] = c.omega[i];
    }
}


void Foam::coupling::slavedFluidInertia::afterParticles
(
    dem::particleCloud& c,
    const label nOwn
) const
{
    const scalarField& Mc = carried(c, M);
    const scalarField& Jc = carried(c, J);
    const vectorField& v0c = carried(c, v0);
    const vectorField& omega0c = carried(c, omega0);
    vectorField& Pc = carried(c, P);
    vectorField& Lc = carried(c, L);
    for (label i = 0; i < nOwn; ++i)
    {
        Pc[i] = Mc[i]*(c.v[i] - v0c[i]);
        Lc[i] = Jc[i]*(c.omega[i] - omega0c[i]);
    }
}


Foam::vector Foam::coupling::slavedFluidInertia::outstanding
(
    const dem::particleCloud& c,
    const label nOwn
) const
{
    if (scalars_ < 0)
    {
        return Zero;
    }
    // (summed in id order, as a whole cloud's: the same bits whatever the
    // DEM's order)
    const vectorField& Pc = carried(c, P);
    vector sum(Zero);
    for (const label i : sortedOrder(SubList<label>(c.id, nOwn)))
    {
        sum += Pc[i];
    }
    return sum;
}


void Foam::coupling::slavedFluidInertia::write
(
    Ostream& os,
    const dem::particleCloud& c,
    const label nOwn,
    const bool whole
) const
{
    // A whole cloud by id, a part in its order with the ids (zero
    // momenta while not attached: the slaved fluid lagged)
    vectorField P0(nOwn, Zero), L0(nOwn, Zero);
    labelList ids(nOwn);
    for (label i = 0; i < nOwn; ++i)
    {
        const label k = whole ? c.id[i] : i;
        ids[k] = c.id[i];
        if (scalars_ >= 0)
        {
            P0[k] = carried(c, P)[i];
            L0[k] = carried(c, L)[i];
        }
    }
    os.writeEntry("nParticles", nOwn);
    if (!whole)
    {
        binaryState::writeBlock(os, "ids", ids.cdata(), nOwn);
    }
    binaryState::writeBlock(os, "pendingMomentum", P0.cdata(), nOwn);
    binaryState::writeBlock(os, "pendingAngularMomentum", L0.cdata(), nOwn);
}


void Foam::coupling::slavedFluidInertia::read
(
    Istream& is,
    dem::particleCloud& c,
    const label nOwn
) const
{
    const label n = binaryState::readEntry<label>(is, "nParticles");
    labelList ids(identity(n));
    token t(is);
    is.putBack(t);
    if (t.isWord() && t.wordToken() == "ids")
    {
        binaryState::readBlock(is, "ids", ids.data(), n);
    }
    vectorField P0(n), L0(n);
    binaryState::readBlock(is, "pendingMomentum", P0.data(), n);
    binaryState::readBlock(is, "pendingAngularMomentum", L0.data(), n);
    if (scalars_ < 0 || n == 0)
    {
        return;
    }

    // Each own particle's values, found by its id
    Map<label> index(2*n);
    forAll(ids, k)
    {
        index.insert(ids[k], k);
    }
    vectorField& Pc = carried(c, P);
    vectorField& Lc = carried(c, L);
    for (label i = 0; i < nOwn; ++i)
    {
        const auto iter = index.cfind(c.id[i]);
        if (!iter.found())
        {
            FatalIOErrorInFunction(is)
                << "The slaved fluid's state has no particle " << c.id[i]
                << " (it holds " << n << "): it is not of these particles"
                << exit(FatalIOError);
        }
        Pc[i] = P0[*iter];
        Lc[i] = L0[*iter];
    }
}


void Foam::coupling::slavedFluidInertia::join
(
    const UPtrList<Istream>& parts,
    Ostream& os
)
{
    // Each part's ids and values, then all in id order (0 .. n-1 once)
    List<labelList> ids(parts.size());
    List<vectorField> P(parts.size()), L(parts.size());
    label n = 0;
    forAll(parts, r)
    {
        Istream& is = const_cast<Istream&>(parts[r]);
        const label m = binaryState::readEntry<label>(is, "nParticles");
        if (m < 0 || m > labelMax/2 - n)
        {
            FatalIOErrorInFunction(is)
                << "nParticles " << m << ": expected a count of particles"
                << exit(FatalIOError);
        }
        ids[r].setSize(m);
        P[r].setSize(m);
        L[r].setSize(m);
        binaryState::readBlock(is, "ids", ids[r].data(), m);
        binaryState::readBlock(is, "pendingMomentum", P[r].data(), m);
        binaryState::readBlock(is, "pendingAngularMomentum", L[r].data(), m);
        n += m;
    }
    vectorField Pall(n, Zero), Lall(n, Zero);
    std::vector<bool> seen(n, false);
    forAll(parts, r)
    {
        forAll(ids[r], k)
        {
            const label id = ids[r][k];
            if (id < 0 || id >= n || seen[id])
            {
                FatalIOErrorInFunction(const_cast<Istream&>(parts[r]))
                    << "Particle id " << id << " is not one of 0 .. "
                    << n - 1 << " once: the processes' slaved-fluid states"
                    << " do not belong together" << exit(FatalIOError);
            }
            seen[id] = true;
            Pall[id] = P[r][k];
            Lall[id] = L[r][k];
        }
    }
    os.writeEntry("nParticles", n);
    binaryState::writeBlock(os, "pendingMomentum", Pall.cdata(), n);
    binaryState::writeBlock(os, "pendingAngularMomentum", Lall.cdata(), n);
}


// ************************************************************************* //
