/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "resultsTable.H"
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

std::vector<std::string> words(const std::string& text)
{
    std::istringstream is(text);
    std::vector<std::string> w;
    std::string s;
    while (is >> s)
    {
        w.push_back(s);
    }
    return w;
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::suspensionAnalysis::resultsTable::read(std::istream& is)
{
    // Comment lines before the first row: header candidates
    std::vector<std::vector<std::string>> comments;
    std::vector<std::size_t> commentLines;

    std::string line;
    std::size_t lineNo = 0;
    while (std::getline(is, line))
    {
        ++lineNo;
        const std::size_t hash = line.find('#');
        if (hash != std::string::npos)
        {
            if (!headerLine_ && words(line.substr(hash + 1)).size())
            {
                comments.push_back(words(line.substr(hash + 1)));
                commentLines.push_back(lineNo);
            }
            line.erase(hash);
        }
        std::vector<std::string> row(words(line));
        if (row.empty())
        {
            continue;
        }
        if (!headerLine_)
        {
            setHeader(comments, commentLines, row.size(), lineNo);
        }
        if (row.size() != columns_.size())
        {
            throw std::runtime_error
            (
                name_ + ":" + std::to_string(lineNo) + ": "
              + std::to_string(row.size()) + " fields, but the header (line "
              + std::to_string(headerLine_) + ") names "
              + std::to_string(columns_.size()) + " columns"
            );
        }
        cells_.push_back(std::move(row));
        lines_.push_back(lineNo);
    }
    if (!headerLine_)
    {
        // No rows: the first comment line, if any
        setHeader(comments, commentLines, 0, lineNo);
    }
}


void Foam::suspensionAnalysis::resultsTable::setHeader
(
    const std::vector<std::vector<std::string>>& comments,
    const std::vector<std::size_t>& lines,
    const std::size_t nFields,
    const std::size_t lineNo
)
{
    if (comments.empty())
    {
        throw std::runtime_error
        (
            name_ + ":" + std::to_string(lineNo)
          + ": no header '# col1 col2 ...' naming the columns before the"
            " first row"
        );
    }

    // The first comment line, or the first that has one name per field
    // (a title line may come before the header)
    std::size_t h = 0;
    for (std::size_t i = 0; i < comments.size(); ++i)
    {
        if (comments[i].size() == nFields)
        {
            h = i;
            break;
        }
    }
    columns_ = comments[h];
    headerLine_ = lines[h];
    for (std::size_t i = 0; i < columns_.size(); ++i)
    {
        if
        (
            std::find(columns_.begin(), columns_.begin() + i, columns_[i])
         != columns_.begin() + i
        )
        {
            throw std::runtime_error
            (
                name_ + ":" + std::to_string(headerLine_) + ": column '"
              + columns_[i] + "' named twice"
            );
        }
    }
}


std::string Foam::suspensionAnalysis::resultsTable::where
(
    const std::size_t row,
    const std::string& c
) const
{
    return name_ + ":" + std::to_string(lines_[row]) + ": column '" + c + "'";
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::suspensionAnalysis::resultsTable::resultsTable
(
    const std::string& fileName
)
:
    name_(fileName),
    headerLine_(0)
{
    std::ifstream is(fileName);
    if (!is.good())
    {
        throw std::runtime_error("Cannot read the results table " + fileName);
    }
    read(is);
}


Foam::suspensionAnalysis::resultsTable::resultsTable
(
    std::istream& is,
    const std::string& name
)
:
    name_(name),
    headerLine_(0)
{
    read(is);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::suspensionAnalysis::resultsTable::found(const std::string& c) const
{
    return std::find(columns_.begin(), columns_.end(), c) != columns_.end();
}


std::size_t Foam::suspensionAnalysis::resultsTable::column
(
    const std::string& c
) const
{
    const auto it = std::find(columns_.begin(), columns_.end(), c);
    if (it == columns_.end())
    {
        require({c});
    }
    return it - columns_.begin();
}


void Foam::suspensionAnalysis::resultsTable::require
(
    const std::vector<std::string>& names
) const
{
    std::string missing;
    for (const std::string& c : names)
    {
        if (!found(c))
        {
            missing += (missing.empty() ? "'" : ", '") + c + "'";
        }
    }
    if (!missing.empty())
    {
        std::string have;
        for (const std::string& c : columns_)
        {
            have += " " + c;
        }
        throw std::runtime_error
        (
            name_ + ":" + std::to_string(headerLine_) + ": no column "
          + missing + " in the header (columns:" + have + ")"
        );
    }
}


const std::string& Foam::suspensionAnalysis::resultsTable::text
(
    const std::size_t row,
    const std::string& c
) const
{
    return cells_.at(row)[column(c)];
}


double Foam::suspensionAnalysis::resultsTable::value
(
    const std::size_t row,
    const std::string& c
) const
{
    const std::string& s = text(row, c);
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(s.c_str(), &end);
    if
    (
        end == s.c_str() || *end != '\0' || errno == ERANGE
     || !std::isfinite(v)
    )
    {
        throw std::runtime_error
        (
            where(row, c) + ": '" + s + "' is not a finite number"
        );
    }
    return v;
}


// ************************************************************************* //
