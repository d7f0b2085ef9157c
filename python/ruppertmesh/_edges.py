"""A triangle mesh's edges and neighbours in numpy, for the refine input
checks (_refine.prepare) and voronoi(): the mesh's own output dictionary is
built in C++ (python/TriangleOutput.cxx)."""

import numpy as np


def edge_table(triangles, vertex_count):
    """The mesh's edges: unique (a < b) pairs, for every triangle side (t, i)
    (the side opposite corner i) its edge id, and per edge the count of
    triangles on it (1: the boundary)."""
    a = triangles[:, [1, 2, 0]].astype(np.int64)
    b = triangles[:, [2, 0, 1]].astype(np.int64)
    keys = np.minimum(a, b) * vertex_count + np.maximum(a, b)
    unique, side_edge, count = np.unique(keys.ravel(), return_inverse=True, return_counts=True)
    edges = np.stack([unique // vertex_count, unique % vertex_count], axis=1)
    return edges, side_edge.reshape(-1, 3), count


def neighbors(side_edge):
    """neighbors[t, i]: the triangle across the side opposite corner i, -1 at the boundary."""
    flat = side_edge.ravel()
    order = np.argsort(flat, kind="stable")
    across = np.full(flat.shape, -1, dtype=np.int64)
    pair = flat[order[1:]] == flat[order[:-1]]
    first, second = order[:-1][pair], order[1:][pair]
    across[first] = second // 3
    across[second] = first // 3
    return across.reshape(-1, 3).astype(np.int32)
