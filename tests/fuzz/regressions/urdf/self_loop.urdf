<robot name="r"><link name="a"/>
<joint name="aa" type="fixed"><parent link="a"/><child link="a"/></joint>
<gazebo reference="a"><sensor type="ray"><ray><scan><horizontal><samples>10</samples></horizontal></scan></ray></sensor></gazebo></robot>
