<robot name="r"><link name="a"/><link name="b"/>
<joint name="ab" type="fixed"><parent link="a"/><child link="b"/></joint>
<joint name="ba" type="fixed"><parent link="b"/><child link="a"/></joint>
<gazebo reference="a"><sensor type="ray"><ray><scan><horizontal><samples>10</samples></horizontal></scan></ray></sensor></gazebo></robot>
