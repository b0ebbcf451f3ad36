#ifndef TIREFIT_IO_DATA_FILE_H_
#define TIREFIT_IO_DATA_FILE_H_

#include <optional>
#include <string>
#include <vector>

#include "tirefit/io/axes.h"
#include "tirefit/io/csv.h"
#include "tirefit/io/dataset.h"
#include "tirefit/status.h"

namespace tirefit {

/// The layout of a data file.
enum class DataFormat {
  kAuto,  ///< MAT for a `.mat` path or a regular file LooksLikeMat; TTC for a `.dat`
          ///< path or a text LooksLikeTtc; else CSV.
  kCsv,   ///< ReadCsv
  kTtc,   ///< ReadTtc
  kMat,   ///< ReadMat (from a path only)
};

/// "auto", "csv", "ttc", "mat", as --data-format spells them.
const char* DataFormatToString(DataFormat format);
bool StringToDataFormat(const std::string& text, DataFormat* format);

/// How ReadDataFile reads a file (the --data-format, --delimiter, --units
/// and --axes flags).
struct DataFileOptions {
  DataFormat format = DataFormat::kAuto;
  CsvOptions csv;
  /// "COLUMN:UNIT,...": units of columns (io/units.h), over the file's own
  /// (a TTC file's units line). "" for none.
  std::string units;
  /// The axes of the values; unset: the format's (CSV ISO-W, TTC SAE).
  std::optional<Axes> axes;
  /// The columns to keep in the dataset (and those --units names); empty:
  /// every column. The cells of the others are checked as strictly (a
  /// malformed one is refused with its line and column) but not stored, so
  /// memory holds only the columns used. A name the file lacks is no error
  /// here: list every name a variable may have (ColumnsForModel).
  std::vector<std::string> columns;

  bool IsValid(std::string* error) const;
};

/// The source name of standard input in messages.
constexpr char kStandardInputName[] = "<stdin>";

/// Reads the data file `path` ("-": standard input, read whole) as
/// `options` say into `dataset`, every column in the file's units and axes
/// (MakeTireData converts the columns a model reads). Errors as ReadCsv,
/// ReadTtc and ReadMat give them (a MATLAB file on standard input:
/// kInvalidInput, matio reads files by name); a --units item that is not COLUMN:UNIT, names a
/// column the file does not have, or an unknown unit: kInvalidInput
/// "--units: ...".
Status ReadDataFile(const std::string& path, const DataFileOptions& options, Dataset* dataset);

/// ReadDataFile for text in memory; `source` names it (and, under kAuto,
/// a source ending in ".dat" is TTC). Not for MATLAB files (kInvalidInput).
Status ParseDataFile(const std::string& text, const std::string& source,
                     const DataFileOptions& options, Dataset* dataset);

}  // namespace tirefit

#endif  // TIREFIT_IO_DATA_FILE_H_
