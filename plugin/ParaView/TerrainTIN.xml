<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="TerrainTIN" class="vtkTerrainTIN" label="Terrain TIN">
      <Documentation
        long_help="An exact Delaunay TIN of elevation points, kept incrementally while points are added, removed and moved."
        short_help="Exact, incremental Delaunay TIN of terrain points.">
        Triangulates the points of the input in the x-y plane, exactly: exact predicates and a
        symbolic perturbation for cocircular and collinear points (DEM grids), so the result is the
        unique Delaunay triangulation with its whole convex hull and no point lost to a tolerance.
        The TIN is kept between updates: when the input changes, only the points that appeared,
        disappeared or moved (matched by the id array, else by exact x and y) are inserted or
        removed. The edit script, Undo and Redo edit the TIN without touching the input. Output:
        the triangles, the points with their data, Slope and Aspect per triangle, and the
        statistics (TIN_*) as field data. Under MPI the points are gathered to rank 0.
      </Documentation>

      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPointSet" />
        </DataTypeDomain>
        <InputArrayDomain name="point_arrays" attribute_type="point" optional="1" />
        <Documentation>Any point set: its points are the elevation points.</Documentation>
      </InputProperty>

      <StringVectorProperty name="ElevationArray" command="SetElevationArrayName"
                            number_of_elements="1" default_values="">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="point_arrays"
                         none_string="(z coordinate)">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The point array holding the elevation; none: the z coordinate.</Documentation>
      </StringVectorProperty>

      <StringVectorProperty name="IdArray" command="SetIdArrayName"
                            number_of_elements="1" default_values="">
        <ArrayListDomain name="array_list" input_domain_name="point_arrays"
                         none_string="(exact x and y)">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          The point array (integer or string) that identifies points across updates, such as survey
          point numbers; none: points are identified by their exact x and y. Ids must be unique.
        </Documentation>
      </StringVectorProperty>

      <IntVectorProperty name="CoordinateSystem" command="SetCoordinateSystem"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Projected (x, y as they are)" />
          <Entry value="1" text="Projected, normalized to the unit square" />
          <Entry value="2" text="Longitude/latitude: transverse Mercator" />
          <Entry value="3" text="Longitude/latitude: UTM/UPS" />
          <Entry value="4" text="Longitude/latitude: local tangent plane" />
        </EnumerationDomain>
        <Documentation>
          How x and y are read. Longitude and latitude (WGS84 degrees, any convention, across the
          antimeridian too) are projected with GeographicLib and triangulated in the projected
          plane; then a power-of-two scale maps the data into the unit square, fitted when the TIN
          is built. Latitudes beyond 90 degrees are errors.
        </Documentation>
      </IntVectorProperty>

      <StringVectorProperty name="UTMZone" command="SetUTMZone"
                            number_of_elements="1" default_values="">
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="CoordinateSystem" value="3" />
        </Hints>
        <Documentation>The UTM zone (33N, 33S, UPSN, UPSS); empty: the data's standard zone.</Documentation>
      </StringVectorProperty>

      <IntVectorProperty name="OutputCoordinates" command="SetOutputCoordinates"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Original" />
          <Entry value="1" text="Projected" />
          <Entry value="2" text="Normalized" />
        </EnumerationDomain>
        <Documentation>
          The coordinates of the output points: the input's own (bit for bit), projected (metres),
          or the unit square (float32 rendering of UTM-size numbers jitters; these do not).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="LocateMethod" command="SetLocateMethod"
                         number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="History DAG" />
          <Entry value="1" text="Walk" />
          <Entry value="2" text="Bucketing" />
        </EnumerationDomain>
        <Documentation>
          Point location: the paper's history DAG (O(log n) expected per edit), walking (a
          spatial-order build, then walks from a grid of vertices near each edit: the default and
          the fastest), or bucketing (conflict lists for the build). The TIN is the same.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="Reorganize" command="SetReorganize"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          With the history DAG: rebuild it when the edits since the last rebuild outnumber the
          points, so that it stays shallow under long editing.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="DuplicatePolicy" command="SetDuplicatePolicy"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Keep first" />
          <Entry value="1" text="Error" />
        </EnumerationDomain>
        <Documentation>
          Points with the x and y of an earlier point: leave them out of the TIN (keep the first,
          count them in TIN_WaitingDuplicates) or fail with an error.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="RebuildFraction" command="SetRebuildFraction"
                            number_of_elements="1" default_values="0.05">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>
          A changed input with more edits than this fraction of its points is rebuilt rather than
          edited (a rebuild starts the history afresh).
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="ComputeSlopeAspect" command="SetComputeSlopeAspect"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Add Slope and Aspect (degrees) as cell arrays.</Documentation>
      </IntVectorProperty>

      <IdTypeVectorProperty name="MaxVersions" command="SetMaxVersions"
                            number_of_elements="1" default_values="100000" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" />
        <Documentation>How many versions Undo can go back.</Documentation>
      </IdTypeVectorProperty>

      <StringVectorProperty name="EditScript" command="SetEditScript"
                            number_of_elements="1" default_values="">
        <Hints>
          <Widget type="multi_line" syntax="text" />
        </Hints>
        <Documentation>
          Edits in the `tin replay` format, one a line: add ID X Y Z, remove ID, move ID X Y Z,
          undo [K], redo [K]. Applied once when it changes; lines appended to an applied script
          apply on their own. A bad line rejects the script with its line number.
        </Documentation>
      </StringVectorProperty>

      <Property name="Undo" command="Undo" panel_widget="command_button">
        <Documentation>Go back one version (by reversing its edge swaps).</Documentation>
      </Property>
      <Property name="Redo" command="Redo" panel_widget="command_button">
        <Documentation>Go forward one version.</Documentation>
      </Property>

      <IdTypeVectorProperty name="Version" command="GetVersion" information_only="1">
        <SimpleIdTypeInformationHelper />
        <Documentation>The current version of the TIN.</Documentation>
      </IdTypeVectorProperty>

      <Hints>
        <ShowInMenu category="Terrain" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
