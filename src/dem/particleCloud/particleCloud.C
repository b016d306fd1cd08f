/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "particleCloud.H"
#include "mathematicalConstants.H"
#include "error.H"
#include <type_traits>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

template<class T>
void reorderList(Foam::List<T>& list, const Foam::labelUList& order)
{
    Foam::List<T> old(std::move(list));
    list.setSize(order.size());
    forAll(order, i)
    {
        list[i] = old[order[i]];
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::dem::particleCloud::setSize(const label n)
{
    id.setSize(n, -1);
    radius.setSize(n, 0);
    mass.setSize(n, 0);
    invMass.setSize(n, 0);
    invInertia.setSize(n, 0);
    invMassKick.setSize(n, 0);
    invInertiaKick.setSize(n, 0);
    x.setSize(n, Zero);
    v.setSize(n, Zero);
    omega.setSize(n, Zero);
    f.setSize(n, Zero);
    torque.setSize(n, Zero);
    fExt.setSize(n, Zero);
    torqueExt.setSize(n, Zero);
    for (scalarField& a : carriedScalars)
    {
        a.setSize(n, 0);
    }
    for (vectorField& a : carriedVectors)
    {
        a.setSize(n, Zero);
    }
}


Foam::label Foam::dem::particleCloud::carryScalars(const label n)
{
    const label first = carriedScalars.size();
    carriedScalars.setSize(first + n, scalarField(size(), 0));
    return first;
}


Foam::label Foam::dem::particleCloud::carryVectors(const label n)
{
    const label first = carriedVectors.size();
    carriedVectors.setSize(first + n, vectorField(size(), Zero));
    return first;
}


void Foam::dem::particleCloud::setMasses(const scalar rho)
{
    forAll(radius, i)
    {
        const scalar r = radius[i];
        mass[i] = rho*(4.0/3.0)*constant::mathematical::pi*r*r*r;
        invMass[i] = 1/mass[i];
        invInertia[i] = 1/(0.4*mass[i]*r*r);
    }
    invMassKick = invMass;
    invInertiaKick = invInertia;
}


void Foam::dem::particleCloud::reorder(const labelUList& order)
{
    forEachArray([&](auto& a) { reorderList(a, order); });
}


void Foam::dem::particleCloud::append(const particleCloud& other)
{
    // The same arrays in the same order on both (forEachArray)
    if
    (
        carriedScalars.size() != other.carriedScalars.size()
     || carriedVectors.size() != other.carriedVectors.size()
    )
    {
        FatalErrorInFunction
            << "Appending particles that carry other values"
            << abort(FatalError);
    }
    List<const void*> theirs;
    other.forEachArray([&](const auto& b) { theirs.append(&b); });
    label k = 0;
    forEachArray
    (
        [&](auto& a)
        {
            const auto& b = *static_cast<const std::decay_t<decltype(a)>*>
            (
                theirs[k++]
            );
            const label n0 = a.size();
            a.setSize(n0 + b.size());
            forAll(b, q)
            {
                a[n0 + q] = b[q];
            }
        }
    );
}


Foam::scalar Foam::dem::particleCloud::kineticEnergy() const
{
    scalar e = 0;
    forAll(radius, i)
    {
        e += 0.5*mass[i]*magSqr(v[i]) + 0.5/invInertia[i]*magSqr(omega[i]);
    }
    return e;
}


// ************************************************************************* //
