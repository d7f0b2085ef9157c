<ServerManagerConfiguration>
  <!--
    RuppertMesh plugin: the proxies ParaView shows for the VTK module
    RuppertMesh::RuppertMeshFilters. Property names are those of the VTK
    setters (command="Set<Name>"), so pvpython reads like the C++ API:
      mesh = RuppertMesh(Input=OpenDataFile('letter-a.poly'), MinimumAngle=30)
  -->
  <ProxyGroup name="filters">
    <SourceProxy name="RuppertMesh"
                 class="vtkRuppertMeshFilter"
                 label="Ruppert Mesh">
      <Documentation
        long_help="Quality triangle mesh of a planar straight-line graph (polylines, polygons, points) by Ruppert's Delaunay refinement."
        short_help="Quality triangle mesh of polylines and PSLGs.">
        Meshes the region bounded by the input's lines and polygons with
        triangles whose angles are all at least Minimum Angle (J. Ruppert,
        A Delaunay Refinement Algorithm for Quality 2-Dimensional Mesh
        Generation, 1995). Every segment of a line or polyline, every edge of
        a polygon (the closing one included) is an input segment: it comes
        out as a chain of mesh edges. Vertex cells are points the mesh must
        contain. The input may lie in any plane (Plane: the best-fit plane by
        default, or XY, YZ, XZ); an input farther from planar than Planarity
        Tolerance is an error naming the farthest point. Holes and regions
        come from the optional Seeds input, or from vertices marked by the
        point array SeedKind (1 hole, 2 region, with RegionAttribute and
        RegionMaxArea), as the Triangle PSLG reader writes them: seeds are
        points, so Transform moves them with the lines. Hole Detection
        decides which enclosed faces are holes: by nesting (regions that
        share borders are all meshed, a separate loop inside a region is a
        hole) or, for Triangle .poly files, only where hole points say.

        The output is an unstructured grid of triangles in the input's plane
        with the cell arrays MinAngle and MaxAngle (degrees), Area,
        RadiusEdgeRatio and Region, the input's point arrays (input vertices
        keep their values; points on segments interpolate along their
        segment; other points interpolate in the input's own constrained
        Delaunay triangulation), the point arrays VertexKind (0 input,
        1 segment split, 2 circumcenter, 3 segment intersection, 4 bounding
        box corner) and InputPointId, one field array per mesher statistic
        (SteinerPoints, Converged, MinAngleReached, ..., the splits refused
        by cause, RefusedAtResolutionLimit, RefusedThinFan,
        RefusedBoundaryRounding, and where the first were, FirstRefusals
        with FirstRefusalCauses), the Steiner placement and maximum angle
        applied (SteinerPlacement, MaximumAngleBound) and the plane used
        (PlaneOrigin, PlaneAxisU, PlaneAxisV, PlaneNormal). A bad input (for
        example all points on one line) gives one error message and an empty
        output.
      </Documentation>

      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
          <DataType value="vtkUnstructuredGrid"/>
          <DataType value="vtkMultiBlockDataSet"/>
          <DataType value="vtkPartitionedDataSet"/>
          <DataType value="vtkPartitionedDataSetCollection"/>
        </DataTypeDomain>
        <Documentation>
          Polydata or an unstructured grid in a plane, or a multiblock (or
          partitioned) dataset of them: each block one region, blocks that
          share a border meshed as one conforming mesh. A PSLG: lines,
          polylines and polygons give the segments, vertices the isolated
          points; triangle strips are ignored. A mesh (an unstructured grid,
          or polydata of triangles only; see Mesh Input): refined as
          Triangle's -r does, every vertex kept. 3D cells are an error. Its
          point arrays are carried to the mesh.
        </Documentation>
      </InputProperty>

      <InputProperty name="Seeds"
                     label="Seeds"
                     command="SetInputConnection"
                     port_index="1"
                     null_on_empty="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPointSet"/>
        </DataTypeDomain>
        <!-- null_on_empty: clearing the property disconnects port 1. -->
        <Hints>
          <Optional/>
        </Hints>
        <Documentation>
          Optional points (any point set), projected into the mesh plane,
          that mark holes and regions. Without point arrays Region and
          MaxArea every point is a hole. With either array a point is a
          region seed: its face of the input gets the attribute Region
          (0 without that array) in the output's Region cell array and the
          largest triangle area MaxArea (0: no bound of its own); a point
          whose Region is NaN is a hole.
        </Documentation>
      </InputProperty>

      <InputProperty name="SizeField"
                     label="Size Field"
                     command="SetInputConnection"
                     port_index="2"
                     null_on_empty="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet"/>
        </DataTypeDomain>
        <Hints>
          <Optional/>
        </Hints>
        <Documentation>
          Optional background dataset (a mesh, an image) whose point array
          named by Size Array Name gives the longest edge wanted near each of its
          points; without it the input's own array is used.
        </Documentation>
      </InputProperty>

      <StringVectorProperty name="SizeArrayName"
                            label="Size Array Name"
                            command="SetSizeArrayName"
                            number_of_elements="1"
                            default_values=""
                            panel_visibility="advanced">
        <Documentation>
          Name of a one-component point array giving the longest edge wanted
          near each point: on the Size Field dataset when one is connected,
          else on the input, interpolated along and between its lines. Empty:
          no size field. The angle bound grades the mesh between regions of
          different size.
        </Documentation>
      </StringVectorProperty>

      <IntVectorProperty name="MeshInput"
                         label="Mesh Input"
                         command="SetMeshInput"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Auto"/>
          <Entry value="1" text="Refine"/>
          <Entry value="2" text="Remesh"/>
          <Entry value="3" text="Constrain every edge"/>
        </EnumerationDomain>
        <Documentation>
          What the input's 2D cells (triangles, quads, polygons) mean.
          Refine (Triangle's -r): they are the starting mesh; its boundary
          edges, the edges between cells of different regions (Region Array
          Name, Area Array Name) and the input's lines are constraints, every
          other edge may flip or split, the domain is the union of the cells
          and every input vertex stays a vertex. Remesh: the same
          constraints, the interior vertices dropped. Constrain every edge:
          every cell edge is a segment and each polygon a region (a map of
          regions). Auto (default): Refine for an unstructured grid and for
          polydata whose 2D cells are all triangles, Constrain every edge for
          other polydata. On mesh input the point data are interpolated
          linearly in the input triangle holding each vertex, the cell data
          copied from the cell holding each triangle's centroid, and the cell
          array InputCellId names that cell.
        </Documentation>
      </IntVectorProperty>

      <StringVectorProperty name="RegionArrayName"
                            label="Region Array Name"
                            command="SetRegionArrayName"
                            number_of_elements="1"
                            default_values=""
                            panel_visibility="advanced">
        <Documentation>
          Mesh input: the cell array whose values are regions; edges between
          cells of different values are constraints and the output's Region
          array takes the value. Empty: the cell array Region when the input
          has one, else one region per connected set of cells.
        </Documentation>
      </StringVectorProperty>

      <StringVectorProperty name="AreaArrayName"
                            label="Area Array Name"
                            command="SetAreaArrayName"
                            number_of_elements="1"
                            default_values=""
                            panel_visibility="advanced">
        <Documentation>
          Mesh input: a one-component cell array giving each cell's largest
          triangle area (Triangle's .area file; 0 or less: no bound of its
          own). A new triangle meets the bound of the cell holding its
          centroid (Triangle's -ra); the borders between bounds are free.
          Empty: none.
        </Documentation>
      </StringVectorProperty>

      <IntVectorProperty name="Plane"
                         label="Plane"
                         command="SetPlane"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Auto"/>
          <Entry value="1" text="XY"/>
          <Entry value="2" text="YZ"/>
          <Entry value="3" text="XZ"/>
        </EnumerationDomain>
        <Documentation>
          The plane the input lies in and the mesh is built in. Auto: an axis
          plane when one coordinate is the same at every input point,
          otherwise the least-squares plane through the points. XY, YZ, XZ:
          that axis plane; the dropped coordinate (z, x or y) must then be
          constant within Planarity Tolerance. Input points keep their
          coordinates exactly; inserted points lie on the plane.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="PlanarityTolerance"
                            label="Planarity Tolerance"
                            command="SetPlanarityTolerance"
                            number_of_elements="1"
                            default_values="1e-6"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          How far an input point may be from the plane, as a fraction of the
          diagonal of the input's bounding box (default 1e-6, room for
          round-off). A point farther away is an error that names it and its
          distance, and the output is empty.
        </Documentation>
      </DoubleVectorProperty>

      <!-- Bounded by a minimum and a maximum, so the panel shows a slider
           with a text box. -->
      <DoubleVectorProperty name="MinimumAngle"
                            label="Minimum Angle"
                            command="SetMinimumAngle"
                            number_of_elements="1"
                            default_values="20">
        <DoubleRangeDomain name="range" min="0" max="45"/>
        <Documentation>
          Lower bound on every triangle angle, in degrees; 0 turns the angle
          criterion off. Ruppert's proof guarantees termination up to about
          20.7 degrees; in practice refinement ends up to about 33 degrees
          with off-centers and up to about 40 with the default locally optimal
          points and relocation. Above that refinement may not end by itself: it then
          stops at an internal limit on the number of inserted points (about
          100000 plus 200 per input vertex) with a warning, and the field
          array Converged is 0. Small input angles cannot be
          improved: triangles next to them may stay below the bound.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="MaximumArea"
                            label="Maximum Area"
                            command="SetMaximumArea"
                            number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Upper bound on the area of every triangle, in the input's units
          squared; 0 turns it off.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="MaximumEdgeLength"
                            label="Maximum Edge Length"
                            command="SetMaximumEdgeLength"
                            number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Upper bound on the longest edge of every triangle; 0 turns it off.
        </Documentation>
      </DoubleVectorProperty>

      <IdTypeVectorProperty name="MaximumSteinerPoints"
                            label="Maximum Steiner Points"
                            command="SetMaximumSteinerPoints"
                            number_of_elements="1"
                            default_values="-1"
                            panel_visibility="advanced">
        <Documentation>
          Most points refinement may insert (segment splits and
          circumcenters); -1 for no limit. When the budget runs out before the
          bounds are met the field array Converged is 0.
        </Documentation>
      </IdTypeVectorProperty>

      <DoubleVectorProperty name="MaximumMemory"
                            label="Maximum Memory"
                            command="SetMaximumMemory"
                            number_of_elements="1"
                            default_values="0"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="-1"/>
        <Documentation>
          The most memory the mesh may take, in MB (2^20 bytes). Before refining, the
          filter estimates how many triangles Maximum Area, Maximum Edge
          Length, the region areas and the size field ask for (on the low
          side), and a request that would need more memory than this is
          refused at once, with one error naming the estimate and an empty
          output, instead of running until memory is gone (and the session
          with it). 0 (the default): the memory the machine has available;
          -1: no check. Memory that runs out anyway gives the same kind of
          error.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="Domain"
                         label="Domain"
                         command="SetDomain"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Interior"/>
          <Entry value="1" text="Convex hull"/>
          <Entry value="2" text="Bounding box"/>
        </EnumerationDomain>
        <Documentation>
          Which part of the plane is meshed. Interior: inside the closed loops
          of segments, minus holes (from loop nesting and hole points).
          Convex hull: the convex hull of the input points. Bounding box: the
          square of Ruppert's paper, three times the input's span, centred on
          it.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="HoleDetection"
                         label="Hole Detection"
                         command="SetHoleDetection"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Auto"/>
          <Entry value="1" text="Nesting"/>
          <Entry value="2" text="Seeds"/>
        </EnumerationDomain>
        <Documentation>
          Which faces enclosed by segments are holes (Interior domain).
          Nesting: all faces of one connected set of lines share one depth,
          one more than the face the set lies in; odd depths are meshed, even
          depths are holes. A map of regions sharing borders keeps every
          region; a separate loop inside a region (a lake, the counter of an
          O) is a hole, an island in that lake is meshed. Seeds: Triangle's
          meaning of a .poly file, every enclosed face is meshed and only hole
          points make holes. Auto (default): Seeds for input read from a
          Triangle .poly or .node file, Nesting otherwise. Under both rules a
          hole seed removes its face and a region seed keeps it. The field
          data HoleRule says which rule was applied, HolesFromNesting and
          HolesFromSeeds how many faces each removed.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="ConformingSegments"
                         label="Conforming Segments"
                         command="SetConformingSegments"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Off: segments are constraints of a constrained Delaunay
          triangulation. On: segments are split until every piece is an edge
          of the Delaunay triangulation (the paper's conforming variant; more
          points).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="SteinerPlacement"
                         label="Steiner Placement"
                         command="SetSteinerPlacement"
                         number_of_elements="1"
                         default_values="2"
                         panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Off-center"/>
          <Entry value="1" text="Circumcenter"/>
          <Entry value="2" text="Locally optimal"/>
        </EnumerationDomain>
        <Documentation>
          Where a skinny triangle is split. Locally optimal (default, Erten
          and Üngör): of the points that see the shortest edge under at least
          the angle bound, the one farthest from every vertex; it converges
          at higher angle bounds (38 degrees; 40 with Relocate Steiner Points) with the fewest triangles.
          Off-center (Üngör): a point on the bisector of its shortest edge no
          farther out than needed for the new triangle to meet the angle
          bound, when that is nearer than its circumcenter. Circumcenter:
          always at the circumcenter, as in Ruppert's paper. The placement
          applied is the field array SteinerPlacement.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="RelocateSteinerPoints"
                         label="Relocate Steiner Points"
                         command="SetRelocateSteinerPoints"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Before a skinny triangle is split, move one of its corners instead
          when that corner is a Steiner point inside the domain and every
          triangle around it then meets the bounds. Fewer triangles at every
          angle bound and convergence up to 40 degrees. Off: insertion only
          (Ruppert's algorithm with the Steiner Placement chosen). The moves
          made are the field array Relocations.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="Coarsen"
                         label="Coarsen"
                         command="SetCoarsen"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          After refinement, merge pairs of free Steiner points into one where
          every bound still holds (with or without Relocate Steiner Points).
          Fewer triangles for more time: on a square with a hole at 30
          degrees (100 k and 1 M triangles) 1-2% fewer triangles where the
          angle bound sets the count, about 11% fewer where an area bound
          does, for 79% more instructions. Off by default. The points merged
          away are the field array RemovedSteinerPoints.
        </Documentation>
      </IntVectorProperty>

      <!-- The older checkbox, kept (hidden) for scripts and state files
           written before SteinerPlacement; see the VTK class. -->
      <IntVectorProperty name="OffCenters"
                         label="Off Centers"
                         command="SetOffCenters"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="never">
        <BooleanDomain name="bool"/>
        <Documentation>
          Kept for older scripts: Off turns the Off-center Steiner Placement
          into Circumcenter (what Off always meant) and leaves the other
          placements alone; On leaves Steiner Placement as it is. The two
          never overwrite each other, so the order they are set in does not
          matter.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="MaximumAngle"
                            label="Maximum Angle"
                            command="SetMaximumAngle"
                            number_of_elements="1"
                            default_values="0"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="180"/>
        <Documentation>
          Upper bound on every triangle angle, in degrees; 0 (or 180) turns it
          off. A triangle with a larger angle is split like a skinny one, at
          input corners too (the field array TrianglesAboveMaxAngleAtInputAngles
          counts the triangles left above it). Every triangle
          has an angle of 60 degrees or more, so a bound from 0 to 60 is an
          error; 90 to 120 is the useful range (no obtuse triangles at 90).
        </Documentation>
      </DoubleVectorProperty>

      <StringVectorProperty name="TraceFile"
                            label="Trace File"
                            command="SetTraceFile"
                            number_of_elements="1"
                            default_values=""
                            panel_visibility="advanced">
        <FileListDomain name="files"/>
        <Hints>
          <AcceptAnyFile/>
          <FileChooser extensions="csv" file_description="CSV files"/>
        </Hints>
        <Documentation>
          A CSV file to trace the refinement into (empty: none): the header
          steiner_points,triangles,min_angle_deg,encroached_queue,bad_queue
          then one row per sample the mesher takes: the Steiner points so far,
          the triangles and their smallest angle then, and the subsegments
          and bad triangles waiting. For plots of the refinement's progress,
          not for production runs (a pass over the mesh per sample); more
          than one thread traces nothing. A file that cannot be written is an
          error.
        </Documentation>
      </StringVectorProperty>

      <IntVectorProperty name="SegmentSplitting"
                         label="Segment Splitting"
                         command="SetSegmentSplitting"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Allowed"/>
          <Entry value="1" text="No Steiner points on the boundary"/>
          <Entry value="2" text="No Steiner points on segments"/>
        </EnumerationDomain>
        <Documentation>
          Where refinement may put Steiner points. Allowed: on any segment. No
          Steiner points on the boundary: the boundary of the meshed domain
          (outer boundary and holes) keeps exactly the input's vertices, so
          two meshes can share it. No Steiner points on segments: no segment
          gets new vertices. Triangles next to such segments may then stay
          below the bounds (see the field arrays MinAngleReached and
          PointsRefusedAtProtectedSegments). Not with Conforming Segments.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="Refine"
                         label="Refine"
                         command="SetRefine"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          On: insert points until the angle, area and edge length bounds are
          met. Off: output the (constrained) Delaunay triangulation of the
          input points, with the domain applied.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="SmoothingIterations"
                         label="Smoothing Iterations"
                         command="SetSmoothingIterations"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="100"/>
        <Documentation>
          Sweeps of smoothing after refinement; 0 (default) is off. Free
          Steiner points move toward their optimal-Delaunay position, never
          input points nor points on segments, and a move is kept only if it
          does not lower the smallest angle around the point and keeps the
          area and edge length bounds. Same triangles, rounder angles; the
          field data reports the angle distribution before and after.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="NumberOfThreads"
                         label="Number Of Threads"
                         command="SetNumberOfThreads"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="256"/>
        <Documentation>
          Threads for the refinement; 1 (default) is the serial engine. When
          the size bounds ask for a large mesh (tens of thousands of triangles
          per thread and more), N threads refine N parts of a coarse mesh at
          once, joined along interfaces both sides share vertex for vertex:
          about 1.6-1.7x faster with 2 threads at 10-100 M triangles, about the
          same number of triangles, the same bounds. Deterministic for a given
          number of threads.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="QuadraticTriangles"
                         label="Quadratic Triangles"
                         command="SetQuadraticTriangles"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Off: linear triangles (VTK_TRIANGLE). On: quadratic triangles
          (VTK_QUADRATIC_TRIANGLE), the same triangles with a node at the
          midpoint of every edge, shared by the two triangles on it; the mesh
          stays straight-sided. Point arrays are interpolated halfway along
          the edge, except VertexKind (5 at a mid-edge node) and InputPointId
          (-1); cell and field data are unchanged.
        </Documentation>
      </IntVectorProperty>

      <Hints>
        <ShowInMenu category="Mesh Generation"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="sources">
    <SourceProxy name="TrianglePolyReader"
                 class="vtkTrianglePolyReader"
                 label="Triangle PSLG Reader">
      <Documentation
        long_help="Reads Triangle's .poly (PSLG) and .node (points) files as polydata."
        short_help="Reads Triangle .poly and .node files.">
        Reads the vertices, segments, holes and regional attributes of a
        .poly file (or the vertices of a .node file; a .poly file without
        vertices takes them from the .node file next to it). Isolated
        vertices become vertex cells, segments line cells, hole points and
        region seeds vertex cells marked by the point array SeedKind (1 hole,
        2 region; RegionAttribute, RegionMaxArea), which the Ruppert Mesh
        filter takes as seeds (and which follow a Transform). Point data
        VertexId, BoundaryMarker and Attribute0, Attribute1, ...; cell data
        SegmentMarker; field data InputFormat (the Ruppert Mesh filter then
        applies Triangle's hole rule), and HolePoints and RegionSeeds (the
        seeds as earlier versions wrote them). A malformed file gives one
        error naming the file and line, and an empty output.
      </Documentation>

      <StringVectorProperty name="FileName"
                            animateable="0"
                            command="SetFileName"
                            number_of_elements="1"
                            panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>
          The .poly or .node file to read; the extension decides the format.
        </Documentation>
      </StringVectorProperty>

      <Hints>
        <ReaderFactory extensions="poly node"
                       file_description="Triangle PSLG files"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
