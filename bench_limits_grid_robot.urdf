<robot name="two">
  <link name="base"><collision><geometry><mesh filename="bench_limits_grid.obj"/></geometry></collision></link>
  <link name="tip"><collision><origin xyz="0 0 500"/><geometry><mesh filename="bench_limits_grid.obj"/></geometry></collision></link>
  <joint name="j" type="revolute"><parent link="base"/><child link="tip"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" velocity="1" effort="1"/></joint>
</robot>
