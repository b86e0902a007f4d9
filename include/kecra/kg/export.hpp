// The knowledge graph in other tools' formats: GraphML (networkx, Gephi, yEd), Graphviz DOT, and
// a Cypher script that recreates the graph in Neo4j (the paper's store). Node properties, the
// embedded text and the kind travel; vectors do not (they are the embedder's, and large).
#pragma once

#include <ostream>
#include <string_view>

#include "kecra/core/enum_names.hpp"
#include "kecra/kg/graph_store.hpp"

namespace kecra::kg {

enum class ExportFormat { kGraphMl, kDot, kCypher };
inline constexpr EnumName<ExportFormat> kExportFormatNames[] = {
    {ExportFormat::kGraphMl, "graphml"}, {ExportFormat::kDot, "dot"}, {ExportFormat::kCypher, "cypher"}};
static_assert(IsCompleteTable(kExportFormatNames));

// Parses "graphml", "dot" or "cypher"; throws InputError naming the text and the choices.
ExportFormat ParseExportFormat(std::string_view name);

// Writes the whole graph in `format` to `out`, nodes by id, then edges by id.
void Export(GraphStore& graph, ExportFormat format, std::ostream& out);

}  // namespace kecra::kg
