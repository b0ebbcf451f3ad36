#ifndef TIREFIT_IO_TTC_FILE_H_
#define TIREFIT_IO_TTC_FILE_H_

#include <map>
#include <string>
#include <string_view>

#include "tirefit/io/dataset.h"
#include "tirefit/status.h"

namespace tirefit {

/// Reads a TTC / Calspan TIRF ASCII run file (`.dat`, as the FSAE Tire Test
/// Consortium distributes them) into `dataset`:
///
///     line 1   a title (anything; ignored)
///     line 2   channel names: ET V N SA IA RL RE P FX FY FZ MX MZ ... SR
///     line 3   one unit per channel: s kph rpm deg deg cm cm kPa N N N N-m ...
///     line 4-  one row of numbers per sample
///
/// The two header lines are split at tabs when the channel line holds one
/// (so that a unit such as "deg C" stays one cell), else at runs of blanks;
/// rows at runs of spaces and tabs. Names must be unique and non-empty,
/// there must be one unit per channel, and every row one plain number per
/// channel (the numbers and line ends are read as ReadCsv reads them).
/// The dataset is in SAE axes, each column in its unit from line 3 (origin
/// "source:3:COLUMN"), and names the channels the models read without
/// --columns (TtcVariableColumns). A unit is looked up only when a model
/// reads its channel (MakeTireData), so "deg C" on a temperature is no
/// error. A missing units line (line 3 holds numbers), units that do not
/// match the channels one to one, a ragged or non-numeric row, a file with
/// no rows: kInvalidInput "source:line:column: what". Unreadable: kIoError.
Status ParseTtc(const std::string& text, const std::string& source, Dataset* dataset);

/// ReadFileToString + ParseTtc.
Status ReadTtc(const std::string& path, Dataset* dataset);

/// The TTC channels that hold model variables: SA alpha, SR kappa, IA
/// gamma, FZ fz, P p, V vx, FX fx, FY fy, MZ mz (by variable name).
const std::map<std::string, std::string>& TtcVariableColumns();

/// Whether `text` looks like a TTC file: its second line, split at blanks,
/// names the channels ET and FZ.
bool LooksLikeTtc(std::string_view text);

}  // namespace tirefit

#endif  // TIREFIT_IO_TTC_FILE_H_
