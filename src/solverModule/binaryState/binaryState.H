/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Namespace
    Foam::binaryState

Description
    Exact binary blocks of the restart files of the modules:
    "key count (raw bytes);" written and read back bit for bit, with the
    key and count checked, and single "key value;" entries.

\*---------------------------------------------------------------------------*/

#ifndef binaryState_H
#define binaryState_H

#include "Istream.H"
#include "Ostream.H"
#include "token.H"
#include "error.H"

namespace Foam
{
namespace binaryState
{

inline void expectKey(Istream& is, const char* key)
{
    word k;
    is >> k;
    if (k != key)
    {
        FatalIOErrorInFunction(is)
            << "Expected entry '" << key << "', found '" << k << "'"
            << exit(FatalIOError);
    }
}


inline void endStatement(Istream& is)
{
    token t(is);
    if (!t.isPunctuation() || t.pToken() != token::END_STATEMENT)
    {
        FatalIOErrorInFunction(is)
            << "Expected ';', found " << t.info() << exit(FatalIOError);
    }
}


template<class T>
T readEntry(Istream& is, const char* key)
{
    expectKey(is, key);
    T value;
    is >> value;
    endStatement(is);
    return value;
}


template<class T>
void writeBlock(Ostream& os, const char* key, const T* data, const size_t n)
{
    os.writeKeyword(key);
    os  << label(n);
    os.write
    (
        reinterpret_cast<const char*>(data),
        std::streamsize(n*sizeof(T))
    );
    os  << token::END_STATEMENT << nl;
}


template<class T>
void readBlock(Istream& is, const char* key, T* data, const size_t n)
{
    expectKey(is, key);
    label count;
    is >> count;
    if (count != label(n))
    {
        FatalIOErrorInFunction(is)
            << "Entry '" << key << "' has " << count << " values, expected "
            << n << exit(FatalIOError);
    }
    is.read(reinterpret_cast<char*>(data), std::streamsize(n*sizeof(T)));
    endStatement(is);
    if (!is.good())
    {
        FatalIOErrorInFunction(is)
            << "Truncated or unreadable entry '" << key << "'"
            << exit(FatalIOError);
    }
}

} // End namespace binaryState
} // End namespace Foam

#endif

// ************************************************************************* //
