<robot name="r"><link name="r0"/><link name="a"/><link name="b"/>
<joint name="j0" type="fixed"><parent link="r0"/><child link="a"/></joint>
<joint name="j1" type="fixed"><parent link="r0"/><child link="b"/></joint>
<joint name="j2" type="fixed"><parent link="b"/><child link="a"/></joint></robot>
