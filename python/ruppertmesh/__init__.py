"""ruppertmesh: quality 2D triangle meshes by Ruppert's Delaunay refinement
(RuppertMesh's engine), numpy in, numpy out.

    ruppertmesh.triangulate(tri, opts)   PyPI triangle's interface:
                                         `import ruppertmesh as triangle`
                                         (also delaunay, convex_hull, voronoi, plot, compare, load;
                                         'r' refines a mesh: tri['triangles'])
    ruppertmesh.read_poly(path)          a .poly/.node file as such a dictionary
    ruppertmesh.mesh(points, segments=..., min_angle=30, max_area=...)
                                         keywords in, a MeshResult out
    ruppertmesh.refine(points, triangles, min_angle=..., triangle_max_area=...)
                                         refine a mesh (Triangle's -r), a MeshResult out
    ruppertmesh.OPTIONS, STATISTICS      the one table of options and of statistics
                                         every face (tool, filter, plugin, Python) reads
    ruppertmesh.vtk.mesh(polydata)       vtkPolyData in, vtkUnstructuredGrid out
    ruppertmesh.pyvista.mesh(polydata)   pyvista.PolyData in, UnstructuredGrid out
    ruppertmesh.to_meshio(result)        a meshio.Mesh

The vtk, pyvista and meshio adapters are pure Python and import those
packages only when used.
"""

from ._engine import OPTIONS, STATISTICS, VERTEX_KINDS
from ._mesh import MeshResult, mesh, refine
from ._quality import triangle_quality
from ._plot import compare, plot
from ._polyfile import load, read_poly
from ._triangle import convex_hull, delaunay, triangulate, voronoi

__version__ = "0.1.0"
__all__ = ["triangulate", "delaunay", "convex_hull", "voronoi", "refine", "plot", "compare", "load", "read_poly", "mesh", "MeshResult", "VERTEX_KINDS", "OPTIONS", "STATISTICS", "triangle_quality", "to_meshio"]


def to_meshio(result):
    """A MeshResult (or a triangulate() dictionary) as a meshio.Mesh: the
    triangles, point data VertexKind, cell data MinAngle and Region."""
    from ._meshio import to_meshio as convert
    return convert(result)


def __getattr__(name):
    # ruppertmesh.vtk and ruppertmesh.pyvista load on first use.
    if name in ("vtk", "pyvista"):
        import importlib
        return importlib.import_module("." + name, __name__)
    raise AttributeError("module 'ruppertmesh' has no attribute %r" % name)
