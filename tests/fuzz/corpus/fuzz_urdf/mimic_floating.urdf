<?xml version="1.0"?>
<robot name="small">
  <link name="a"><collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision></link>
  <link name="b"><collision><origin xyz="0 0 0.1" rpy="0 0 0"/><geometry><sphere radius="0.05"/></geometry></collision></link>
  <link name="c"><collision><geometry><mesh filename="package://pkg/meshes/c.stl" scale="0.001 0.001 0.001"/></geometry></collision></link>
  <joint name="j1" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="j2" type="continuous"><parent link="b"/><child link="c"/><origin xyz="0 0 0.2" rpy="0 1.57 0"/><axis xyz="1 0 0"/><mimic joint="j1" multiplier="2" offset="0.1"/></joint>
</robot>
