/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Namespace
    Foam::binaryState

Description
    Exact binary blocks of the restart files of the modules:
    "key count (raw bytes) checksum;" written and read back bit for bit,
    with the key, the count and a 64-bit checksum of the bytes checked (a
    damaged file is refused, not read as a wrong start; blocks written
    without a checksum are read unchecked), and single "key value;"
    entries.

\*---------------------------------------------------------------------------*/

#ifndef binaryState_H
#define binaryState_H

#include "Istream.H"
#include "Ostream.H"
#include "token.H"
#include "error.H"
#include <cstdint>
#include <cstring>
#include <cstdio>

namespace Foam
{
namespace binaryState
{

//- The next word is key, or refuse (with what the file then is, if known)
inline void expectKey(Istream& is, const char* key, const char* hint = "")
{
    word k;
    is >> k;
    if (k != key)
    {
        FatalIOErrorInFunction(is)
            << "Expected entry '" << key << "', found '" << k << "'"
            << (*hint ? ": " : "") << hint << exit(FatalIOError);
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
T readEntry(Istream& is, const char* key, const char* hint = "")
{
    expectKey(is, key, hint);
    T value;
    is >> value;
    endStatement(is);
    return value;
}


//- 64-bit checksum of n bytes: eight bytes at a time, multiply and
//  xor-shift (fast enough for the fluid's populations at every write)
inline uint64_t checksum(const char* bytes, const size_t n)
{
    uint64_t h = 0x9e3779b97f4a7c15ULL ^ n;
    size_t i = 0;
    for (; i + 8 <= n; i += 8)
    {
        uint64_t w;
        std::memcpy(&w, bytes + i, 8);
        h = (h ^ w)*0xff51afd7ed558ccdULL;
        h ^= h >> 32;
    }
    for (; i < n; ++i)
    {
        h = (h ^ uint64_t(static_cast<unsigned char>(bytes[i])))
           *0xc4ceb9fe1a85ec53ULL;
    }
    return h ^ (h >> 29);
}


//- The checksum as a word: 'h' and 16 hex digits
inline word checksumWord(const char* bytes, const size_t n)
{
    char buf[20];
    std::snprintf
    (
        buf, sizeof(buf), "h%016llx",
        static_cast<unsigned long long>(checksum(bytes, n))
    );
    return word(buf);
}


template<class T>
void writeBlock(Ostream& os, const char* key, const T* data, const size_t n)
{
    os.writeKeyword(key);
    os  << label(n);
    const char* bytes = reinterpret_cast<const char*>(data);
    os.write(bytes, std::streamsize(n*sizeof(T)));
    os  << token::SPACE << checksumWord(bytes, n*sizeof(T))
        << token::END_STATEMENT << nl;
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
    char* bytes = reinterpret_cast<char*>(data);
    is.read(bytes, std::streamsize(n*sizeof(T)));
    if (!is.good())
    {
        FatalIOErrorInFunction(is)
            << "Truncated or unreadable entry '" << key << "'"
            << exit(FatalIOError);
    }
    token t(is);
    if (t.isWord())
    {
        const word expected(checksumWord(bytes, n*sizeof(T)));
        if (t.wordToken() != expected)
        {
            FatalIOErrorInFunction(is)
                << "Entry '" << key << "' is damaged: its checksum is "
                << expected << ", the file says " << t.wordToken() << nl
                << "    Restart from an earlier time directory, or delete"
                << " this one" << exit(FatalIOError);
        }
    }
    else
    {
        is.putBack(t);
    }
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
