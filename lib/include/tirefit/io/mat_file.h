#ifndef TIREFIT_IO_MAT_FILE_H_
#define TIREFIT_IO_MAT_FILE_H_

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "tirefit/io/dataset.h"
#include "tirefit/status.h"

namespace tirefit {

/// Reads a MATLAB `.mat` run file (MAT 5, its compressed form 7, or the
/// HDF5-based 7.3; through matio, Debian's libmatio) as the FSAE Tire Test
/// Consortium distributes the Calspan TIRF runs beside the ASCII `.dat`:
/// each channel a numeric vector variable named as the channel (ET, V, N,
/// SA, IA, ..., SR), plus a struct `channel` whose fields `name` and `units`
/// are cell arrays of strings listing the channels and their units, and a
/// few strings (`tireid`, `testid`, `source`, ...).
///
/// The channels: those `channel.name` lists, in its order (the order of the
/// `.dat`'s columns), with the units `channel.units` gives; without a
/// `channel` struct, every numeric variable in the order of the file, with
/// the units of the Calspan ASCII_SI files by name (MatDefaultUnits). Other
/// variables (strings, cells, structs) are not channels. A channel's values
/// may be stored as double, single or any integer class; they are read as
/// doubles. The dataset is in SAE axes, row r of it is row r + 1 of the
/// vectors (Dataset::line, so messages say "run.mat:ROW"), and names the
/// channels the models read without --columns as a TTC file does
/// (TtcVariableColumns).
///
/// Only the channels in `columns` are stored (empty: every channel); the
/// others are checked (class, shape, length) but their values not read.
/// A channel that is complex, sparse, a matrix, empty, or of another length
/// than the others, a `channel` list naming a variable the file lacks, a
/// file without channels, a damaged file: kInvalidInput "path: what",
/// naming the variable. A missing or unreadable file: kIoError.
/// Thread-safe (matio and HDF5 are not: reads take turns).
Status ReadMat(const std::string& path, const std::vector<std::string>& columns, Dataset* dataset);

/// The units of the Calspan ASCII_SI run files by channel name (ET s, V
/// kph, N rpm, SA deg, IA deg, RL cm, RE cm, P kPa, FX FY FZ N, MX MZ N-m,
/// NFX NFY unitless, RST TSTI TSTC TSTO AMBTMP deg C, SR SAE), which a
/// `.mat` without `channel.units` is taken to be in.
const std::vector<std::pair<std::string, std::string>>& MatDefaultUnits();

/// Whether `bytes` begin as a MAT 5 / 7 / 7.3 file does: "MATLAB 5.0
/// MAT-file" or "MATLAB 7.3 MAT-file".
bool LooksLikeMat(std::string_view bytes);

}  // namespace tirefit

#endif  // TIREFIT_IO_MAT_FILE_H_
