#ifndef TIREFIT_SRC_IO_MAT5_STRUCTURE_H_
#define TIREFIT_SRC_IO_MAT5_STRUCTURE_H_

#include <cstddef>
#include <string>

#include "tirefit/status.h"

namespace tirefit {

/// Checks that the top-level data elements of MAT 5 / 7 file `path` (a
/// 128-byte header, then elements of an 8-byte tag, type and size, and
/// their bytes, padded to 8 unless compressed) end where the file does,
/// that each compressed one inflates whole, and that each variable's
/// structure, inflated or not, holds together (tags, sizes, array flags,
/// dimensions, name, values against the dimensions, cells, struct field
/// names and fields, each within its parent's bytes; the MAT-File Format,
/// "miMATRIX Format"), before matio reads it: matio trusts the sizes it
/// reads, and on damage reads wrong data without a word, loops over
/// billions of elements, or allocates gigabytes; it stops at a truncated
/// element without a word, and the variables after it would be missing.
/// kInvalidInput naming the variable's and the element's byte.
Status CheckMat5Elements(const std::string& path);

/// Whether the first `size` bytes of a file, `header`, are a MAT 5 / 7 or
/// 7.3 file's header: at bytes 124 to 127, where matio looks, the version
/// (0x0100; 0x0200 for 7.3) and the byte-order mark ("IM", or "MI" when
/// written big-endian).
bool HasMat5Header(const unsigned char* header, size_t size);

/// Whether `header` begins as a MAT 4 file's first variable does: its type
/// MOPT as a decimal number, little- or big-endian (M 0-4: the byte order;
/// O 0; P 0-5: the precision; T 0-2: full, text or sparse).
bool LooksLikeMat4(const unsigned char* header, size_t size);

}  // namespace tirefit

#endif  // TIREFIT_SRC_IO_MAT5_STRUCTURE_H_
