/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::suspensionAnalysis::resultsTable

Description
    A whitespace-separated table whose first comment line names the
    columns, such as the study's results table written by the sweep runner:
    \verbatim
    # group point phi gammaDot tau tau_err status
    base   1     0.30 100      2.1 0.04    ok
    base   2     0.30 300      6.0 0.11    diverged
    \endverbatim

    The header is the first comment line, or, when a title line comes
    first, the first comment line before the rows with one name per field.
    Cells are kept as text and converted when asked for, so that a row
    whose status is not ok may hold anything in its numeric columns, and
    columns the analysis does not know are carried along. Other comment
    lines and text after a '#' are ignored. Every error (std::runtime_error)
    names the file and, where there is one, the line and the column.

SourceFiles
    resultsTable.C

\*---------------------------------------------------------------------------*/

#ifndef suspensionAnalysis_resultsTable_H
#define suspensionAnalysis_resultsTable_H

#include <iosfwd>
#include <string>
#include <vector>

namespace Foam
{
namespace suspensionAnalysis
{

/*---------------------------------------------------------------------------*\
                        Class resultsTable Declaration
\*---------------------------------------------------------------------------*/

class resultsTable
{
    // Private Data

        //- File name, for messages
        std::string name_;

        //- Line of the header
        std::size_t headerLine_;

        //- Column names
        std::vector<std::string> columns_;

        //- Cells by row
        std::vector<std::vector<std::string>> cells_;

        //- Line number of each row in the file
        std::vector<std::size_t> lines_;


    // Private Member Functions

        //- Read the header and the rows
        void read(std::istream& is);

        //- Take the header from the comment lines before the first row
        //  (of nFields fields, at lineNo)
        void setHeader
        (
            const std::vector<std::vector<std::string>>& comments,
            const std::vector<std::size_t>& lines,
            const std::size_t nFields,
            const std::size_t lineNo
        );

        //- "file:line: column 'c'" for messages
        std::string where(const std::size_t row, const std::string& c) const;


public:

    // Constructors

        //- Read a file
        explicit resultsTable(const std::string& fileName);

        //- Read a stream; name is used in messages
        resultsTable(std::istream& is, const std::string& name);


    // Member Functions

        //- The file name
        const std::string& name() const
        {
            return name_;
        }

        //- Column names, in file order
        const std::vector<std::string>& columns() const
        {
            return columns_;
        }

        //- Whether the table has the column
        bool found(const std::string& column) const;

        //- Index of a column; throws naming the file and the column
        std::size_t column(const std::string& column) const;

        //- Throws naming the file and every column of names it lacks
        void require(const std::vector<std::string>& names) const;

        //- Number of rows
        std::size_t size() const
        {
            return cells_.size();
        }

        //- Line of a row in the file (1-based)
        std::size_t line(const std::size_t row) const
        {
            return lines_[row];
        }

        //- A cell as text
        const std::string& text
        (
            const std::size_t row,
            const std::string& column
        ) const;

        //- A cell as a finite number; throws naming file, line and column
        double value(const std::size_t row, const std::string& column) const;
};

} // End namespace suspensionAnalysis
} // End namespace Foam

#endif

// ************************************************************************* //
