"""Graph construction for the GNS: radius-graph neighbour search without torch-cluster / pyg-lib."""

from matgns.graph.neighbors import METHODS, radius_graph

__all__ = ["METHODS", "radius_graph"]
