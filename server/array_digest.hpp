// A digest of a typed array's contents, so that the page can say which arrays it already has
// ("known" in a binary `get`, docs/session-protocol.md) and the server sends only those that
// changed: after a HeightSolve param only the heights and forces change, not the faces and
// edges of a 10^5-vertex network (~5 MB of the ~12 MB).
#pragma once

#include <string>

#include "vaultgraph/engine/value_arrays.hpp"

namespace vaultgraph::server {

/// 16 hex digits of a 64-bit hash of the array's element type, shape and bytes. Equal
/// contents give equal digests (on every run: no seed); a changed element always changes it
/// (each step of the hash is a bijection of its state). Not cryptographic: the page is trusted
/// not to forge digests of its own arrays.
std::string arrayDigest(const ValueArray& array, std::size_t bytes);

/// Whether `array` is points in 3D as doubles ([n, 3] float64): the arrays whose z column
/// may be sent alone ("z_only" in array_message.hpp).
bool isPoints3(const ValueArray& array);

/// The digest of the x and y columns of a points array (isPoints3): equal when only z changed.
/// (Another start state than arrayDigest's, so the two are unrelated hashes.)
std::string xyDigest(const ValueArray& array);

}  // namespace vaultgraph::server
