// A value's typed arrays as one binary WebSocket message, so that geometry reaches the page
// as typed arrays instead of JSON text (a 10^5-vertex network is ~10 MB of arrays):
//
//   bytes 0..3   header length H (uint32, little-endian)
//   bytes 4..    the header, H bytes of UTF-8 JSON: the session reply ({"id", "ok", "type",
//                "value": the value's non-array members}) plus "message_bytes" (the whole
//                message's length) and "arrays": [{"name", "element": "float64"|"int32"|
//                "uint8", "shape", "digest", "offset", "bytes"}], points in 3D ([n, 3]
//                float64) also with "xy_digest" (of their x and y columns); an array whose
//                digest the request gave in "known" is listed with "unchanged": true and no
//                offset or bytes (it is not sent again); a points array whose xy digest the
//                request gave ("known_xy") but not its digest is listed with "z_only": true
//                and its bytes are the n z values (a HeightSolve param moves only the heights);
//                with `sparse`, an array most of whose rows (first dimension) are all zero
//                bytes is listed with "sparse_rows": K and its bytes are the K indices of the
//                other rows (int32, zero-padded to a multiple of 8) then those K rows (the
//                reaction vectors: non-zero at the supports only; of z_only and sparse rows,
//                both possible, the smaller); an array the request
//                named in "float32" (float64 arrays only) is listed with "element": "float32"
//                and its elements go as the nearest floats (half the bytes: what the page
//                draws with), in every form above; its digests stay those of the doubles
//   then         each array's bytes at its offset (from the message start, a multiple of 8,
//                so the page views them in place as Float64Array / Int32Array / Uint8Array)
//
// Numbers are in the host's byte order (little-endian on every platform we build for).
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "vaultgraph/engine/value.hpp"
#include "vaultgraph/engine/value_arrays.hpp"

namespace vaultgraph::server {

/// The message for `value` (which must be an ArrayValue); `reply` holds id/ok/type. With
/// `only` non-empty, just the arrays it names (in the value's order); a name the value does
/// not have throws std::invalid_argument naming the ones it has. `known`: digests
/// (array_digest.hpp) of arrays the receiver has; those equal to the array's are not sent.
/// `knownXy`: xy digests of points arrays the receiver has; where one is equal to the
/// array's (and its digest is not), only the z column is sent. `sparse`: an array whose
/// non-zero rows with their indices take less than half its bytes is sent as those.
/// `asFloat32`: float64 arrays sent as float32; a name that is not among the arrays sent, or
/// an array of another element type, throws std::invalid_argument. A `reply` with a
/// "timing" object gets "pack_ms" in it: the ms spent here before the header is written.
std::string arrayMessage(nlohmann::json reply, const ArrayValue& arrays,
                         const std::vector<std::string>& only = {},
                         const std::map<std::string, std::string>& known = {},
                         const std::map<std::string, std::string>& knownXy = {},
                         bool sparse = false, const std::vector<std::string>& asFloat32 = {});

}  // namespace vaultgraph::server
