// The engine's public headers in one include: values, node types, registry, graph files,
// the cache and the evaluator. Hosts normally include <vaultgraph/vaultgraph.hpp> instead.
#pragma once

#include "vaultgraph/engine/cache.hpp"
#include "vaultgraph/engine/diagnostic.hpp"
#include "vaultgraph/engine/graph.hpp"
#include "vaultgraph/engine/graph_spec.hpp"
#include "vaultgraph/engine/hash.hpp"
#include "vaultgraph/engine/input_file.hpp"
#include "vaultgraph/engine/json_data.hpp"
#include "vaultgraph/engine/json_source.hpp"
#include "vaultgraph/engine/json_text.hpp"
#include "vaultgraph/engine/node_reference.hpp"
#include "vaultgraph/engine/node_type.hpp"
#include "vaultgraph/engine/param_link.hpp"
#include "vaultgraph/engine/process_memory.hpp"
#include "vaultgraph/engine/registry.hpp"
#include "vaultgraph/engine/sweep.hpp"
#include "vaultgraph/engine/sweep_table.hpp"
#include "vaultgraph/engine/value.hpp"
