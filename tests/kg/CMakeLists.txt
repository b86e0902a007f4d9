# The knowledge graph: its store, and its exports read back by networkx, Graphviz and a Cypher reader.
kecra_add_test(kecra_kg_test SOURCES graph_store_test.cpp export_test.cpp LIBS kecra_kg LABELS kg)
