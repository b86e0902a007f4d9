#include "kecra/kg/export.hpp"

#include <cstdio>
#include <string>

#include "kecra/core/error.hpp"

namespace kecra::kg {
namespace {

constexpr std::string_view kReplacement = "\xEF\xBF\xBD";  // U+FFFD, for bytes that are not UTF-8
constexpr std::size_t kDotLabelChars = 60;                 // code points of a DOT label's text line

// Calls emit(code point, its UTF-8 bytes) per character of `text`; an invalid byte becomes U+FFFD.
template <typename Emit>
void ForEachChar(std::string_view text, Emit&& emit) {
  for (std::size_t i = 0; i < text.size();) {
    const auto b = static_cast<unsigned char>(text[i]);
    const std::size_t n = b < 0x80 ? 1 : b >= 0xC2 && b <= 0xDF ? 2 : b >= 0xE0 && b <= 0xEF ? 3 : b >= 0xF0 && b <= 0xF4 ? 4 : 0;
    char32_t cp = n == 1 ? b : n == 2 ? b & 0x1Fu : n == 3 ? b & 0x0Fu : b & 0x07u;
    bool ok = n > 0 && i + n <= text.size();
    for (std::size_t j = 1; ok && j < n; ++j) {
      const auto c = static_cast<unsigned char>(text[i + j]);
      ok = (c & 0xC0) == 0x80;
      cp = (cp << 6) | (c & 0x3Fu);
    }
    ok = ok && !(n == 3 && cp < 0x800) && !(n == 4 && (cp < 0x10000 || cp > 0x10FFFF)) && !(cp >= 0xD800 && cp <= 0xDFFF);
    if (ok) {
      emit(cp, text.substr(i, n));
      i += n;
    } else {
      emit(char32_t{0xFFFD}, kReplacement);
      ++i;
    }
  }
}

// `cp` as a numeric escape, e.g. Hex("&#x", 0x1F, ";", 1) == "&#x1F;".
std::string Hex(const char* prefix, char32_t cp, const char* suffix, int digits) {
  char buffer[16];
  std::snprintf(buffer, sizeof buffer, "%0*X", digits, static_cast<unsigned>(cp));
  return prefix + std::string(buffer) + suffix;
}

// `text` as XML character data or attribute value; characters XML 1.0 forbids become U+FFFD.
std::string Xml(std::string_view text) {
  std::string out;
  ForEachChar(text, [&](char32_t cp, std::string_view bytes) {
    switch (cp) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      case '\t': case '\n': case '\r': out += Hex("&#x", cp, ";", 1); break;  // references survive normalisation
      default: out += (cp < 0x20 || cp == 0xFFFE || cp == 0xFFFF) ? kReplacement : bytes;
    }
  });
  return out;
}

// `text` inside a DOT "..." label: at most kDotLabelChars characters (then an ellipsis), line breaks as \n.
std::string DotLabelText(std::string_view text) {
  std::string out;
  std::size_t count = 0, cut = 0;  // characters seen; out's size before the last one that fits with an ellipsis
  ForEachChar(text, [&](char32_t cp, std::string_view bytes) {
    if (++count > kDotLabelChars) return;
    if (count == kDotLabelChars) cut = out.size();
    switch (cp) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '&': out += "&amp;"; break;  // Graphviz decodes entities in labels
      case '\n': out += "\\n"; break;
      case '\t': out += ' '; break;
      default: if (cp >= 0x20 && cp != 0x7F) out += bytes;  // other control characters are dropped
    }
  });
  if (count > kDotLabelChars) {
    out.resize(cut);
    out += "\xE2\x80\xA6";  // U+2026
  }
  return out;
}

// `text` as a Cypher string literal in single quotes.
std::string CypherString(std::string_view text) {
  std::string out = "'";
  ForEachChar(text, [&](char32_t cp, std::string_view bytes) {
    switch (cp) {
      case '\\': out += "\\\\"; break;
      case '\'': out += "\\'"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default: out += (cp < 0x20 || cp == 0x7F) ? Hex("\\u", cp, "", 4) : std::string(bytes);
    }
  });
  return out + "'";
}

// `name` as a Cypher identifier in backticks (backticks doubled).
std::string CypherName(std::string_view name) {
  std::string out = "`";
  ForEachChar(name, [&](char32_t cp, std::string_view bytes) { out += cp == '`' ? std::string("``") : std::string(bytes); });
  return out + "`";
}

// The graph as GraphML: string attributes declared once, directed edges.
void WriteGraphMl(GraphStore& graph, std::ostream& out) {
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         "<graphml xmlns=\"http://graphml.graphdrawing.org/xmlns\" "
         "xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" xsi:schemaLocation=\"http://graphml.graphdrawing.org/xmlns "
         "http://graphml.graphdrawing.org/xmlns/1.0/graphml.xsd\">\n";
  for (const char* name : {"kind", "key", "text", "created_at", "properties"}) {
    out << "  <key id=\"node_" << name << "\" for=\"node\" attr.name=\"" << name << "\" attr.type=\"string\"/>\n";
  }
  for (const char* name : {"kind", "properties"}) {
    out << "  <key id=\"edge_" << name << "\" for=\"edge\" attr.name=\"" << name << "\" attr.type=\"string\"/>\n";
  }
  out << "  <graph id=\"kg\" edgedefault=\"directed\">\n";
  for (const Node& n : graph.Nodes()) {
    out << "    <node id=\"n" << n.id << "\">\n";
    const std::pair<const char*, std::string> data[] = {
        {"kind", n.kind}, {"key", n.key}, {"text", n.text}, {"created_at", n.created_at}, {"properties", n.properties.dump()}};
    for (const auto& [name, value] : data) out << "      <data key=\"node_" << name << "\">" << Xml(value) << "</data>\n";
    out << "    </node>\n";
  }
  for (const Edge& e : graph.Edges()) {
    out << "    <edge id=\"e" << e.id << "\" source=\"n" << e.source << "\" target=\"n" << e.target << "\">\n"
        << "      <data key=\"edge_kind\">" << Xml(e.kind) << "</data>\n"
        << "      <data key=\"edge_properties\">" << Xml(e.properties.dump()) << "</data>\n"
        << "    </edge>\n";
  }
  out << "  </graph>\n</graphml>\n";
}

// The graph as Graphviz DOT: boxes labelled by kind and short text (or key), edges by kind.
void WriteDot(GraphStore& graph, std::ostream& out) {
  out << "digraph kg {\n  node [shape=box];\n";
  for (const Node& n : graph.Nodes()) {
    out << "  n" << n.id << " [label=\"" << DotLabelText(n.kind) << "\\n" << DotLabelText(n.text.empty() ? n.key : n.text)
        << "\"];\n";
  }
  for (const Edge& e : graph.Edges()) {
    out << "  n" << e.source << " -> n" << e.target << " [label=\"" << DotLabelText(e.kind) << "\"];\n";
  }
  out << "}\n";
}

// The graph as a Cypher script for Neo4j: an index on kg_id, a CREATE per node, a MATCH ... CREATE per edge.
void WriteCypher(GraphStore& graph, std::ostream& out) {
  const std::vector<Node> nodes = graph.Nodes();
  const std::vector<Edge> edges = graph.Edges();
  out << "// kecra knowledge graph as Cypher: " << nodes.size() << " nodes, " << edges.size() << " edges.\n"
      << "// Every node also has the label KgNode and its kecra id as kg_id; properties is its JSON object as text.\n"
      << "// Load into an empty Neo4j database: cypher-shell -u neo4j -p <password> -f <this file>\n"
      << "CREATE INDEX kg_node_id IF NOT EXISTS FOR (n:KgNode) ON (n.kg_id);\n"
      << "CALL db.awaitIndexes(300);\n";
  for (const Node& n : nodes) {
    out << "CREATE (:" << CypherName(n.kind) << ":KgNode {kg_id: " << n.id << ", key: " << CypherString(n.key)
        << ", text: " << CypherString(n.text) << ", created_at: " << CypherString(n.created_at)
        << ", properties: " << CypherString(n.properties.dump()) << "});\n";
  }
  for (const Edge& e : edges) {
    out << "MATCH (a:KgNode {kg_id: " << e.source << "}), (b:KgNode {kg_id: " << e.target << "}) CREATE (a)-[:"
        << CypherName(e.kind) << " {kg_id: " << e.id << ", properties: " << CypherString(e.properties.dump()) << "}]->(b);\n";
  }
}

}  // namespace

// Maps a format name to its value, or throws InputError listing the choices.
ExportFormat ParseExportFormat(std::string_view name) {
  if (const auto format = ValueOf(kExportFormatNames, name)) return *format;
  throw InputError("unknown export format '" + std::string(name) + "' (expected " + NameList(kExportFormatNames) + ")");
}

// Writes the whole graph in `format`; the caller checks the stream for write errors.
void Export(GraphStore& graph, ExportFormat format, std::ostream& out) {
  switch (format) {
    case ExportFormat::kGraphMl: WriteGraphMl(graph, out); break;
    case ExportFormat::kDot: WriteDot(graph, out); break;
    case ExportFormat::kCypher: WriteCypher(graph, out); break;
  }
}

}  // namespace kecra::kg
