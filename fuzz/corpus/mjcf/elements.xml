<mujoco>
<compiler angle="radian" inertiafromgeom="auto"/>
<default><joint type="hinge" axis="0 -1 0" range="-1 1"/><geom type="sphere" size="0.1"/><motor gear="2" ctrlrange="-1 1"/></default>
<worldbody>
<geom type="plane" size="1 1 1"/>
<body name="a" pos="0 0 1"><joint name="s" type="slide" axis="1 0 0"/>
<geom type="box" size="0.1 0.2 0.3" mass="2"/>
<body pos="0 0 -1"><geom type="sphere" size="0.1" pos="0.5 0 0"/></body>
<body name="b" pos="1 0 0"><joint name="h"/><inertial pos="0.2 0 0" mass="3" diaginertia="1 0.5 1"/>
<geom type="capsule" size="0.05 0.2" contype="0" conaffinity="0"/></body>
</body>
</worldbody>
<actuator><motor joint="h"/></actuator>
</mujoco>
