/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Namespace
    Foam::inputChecks

Description
    Reading dictionary entries with errors a user can act on: each failure
    is a FatalIOError that names the file, the line of the entry, the key,
    the value found, and what is allowed (OpenFOAM's getCheck only says
    "invalid input").

SourceFiles
    inputChecks.C

\*---------------------------------------------------------------------------*/

#ifndef inputChecks_H
#define inputChecks_H

#include "dictionary.H"
#include "wordList.H"
#include "error.H"

namespace Foam
{
namespace inputChecks
{

//- FatalIOError located at the entry 'key' of dict (or at dict if absent)
[[noreturn]] void fatal
(
    const dictionary& dict,
    const word& key,
    const std::string& message
);

//- A word list as "(a b c)" (no size prefix, no quotes), for messages
std::string listText(const wordList& words);

//- The file (top-level dictionary) and line of an entry, for messages
string location(const dictionary& dict, const word& key);

//- A mandatory scalar in (min, max) or [min, max]
scalar getScalar
(
    const dictionary& dict,
    const word& key,
    const scalar min,
    const scalar max,
    const bool openMin = false,
    const std::string& hint = ""
);

//- An optional scalar in [min, max] (or (min, max] with openMin)
scalar getScalarOrDefault
(
    const dictionary& dict,
    const word& key,
    const scalar deflt,
    const scalar min,
    const scalar max,
    const bool openMin = false,
    const std::string& hint = ""
);

//- A mandatory positive scalar
scalar getPositive
(
    const dictionary& dict,
    const word& key,
    const std::string& hint = ""
);

//- An integer in [min, max]
label getLabelOrDefault
(
    const dictionary& dict,
    const word& key,
    const label deflt,
    const label min,
    const label max
);

//- A word among the allowed ones (mandatory if deflt is empty)
word getChoice
(
    const dictionary& dict,
    const word& key,
    const wordList& allowed,
    const word& deflt = word::null
);

//- A mandatory entry of any readable type, with a clear message if absent
template<class T>
T get(const dictionary& dict, const word& key, const std::string& hint = "")
{
    if (!dict.found(key, keyType::LITERAL))
    {
        fatal
        (
            dict, key,
            "Missing entry '" + key + "'"
          + (hint.empty() ? std::string() : "\n    " + hint)
        );
    }
    return dict.get<T>(key, keyType::LITERAL);
}

//- Refuse an entry that is not a list "( ... )" or "N( ... )" with N >= 0
//  (OpenFOAM's List reader aborts on a negative size such as "-1")
void checkListEntry(const dictionary& dict, const word& key);

//- A mandatory list entry (List<T>), refused clearly if it is not a list
template<class ListType>
ListType getList
(
    const dictionary& dict,
    const word& key,
    const std::string& hint = ""
)
{
    if (dict.found(key, keyType::LITERAL))
    {
        checkListEntry(dict, key);
    }
    return get<ListType>(dict, key, hint);
}

//- An optional list entry (List<T>), refused clearly if it is not a list
template<class ListType>
ListType getListOrDefault
(
    const dictionary& dict,
    const word& key,
    const ListType& deflt
)
{
    if (!dict.found(key, keyType::LITERAL))
    {
        return deflt;
    }
    checkListEntry(dict, key);
    return dict.get<ListType>(key, keyType::LITERAL);
}

} // End namespace inputChecks
} // End namespace Foam

#endif

// ************************************************************************* //
