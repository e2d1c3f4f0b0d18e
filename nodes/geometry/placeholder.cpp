// Placeholder translation unit until the geometry library lands (issue 3).
namespace vaultgraph::geometry {}
