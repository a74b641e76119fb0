<mujoco><worldbody><light pos="0 0 3" dir="0 0 -1"/>
<geom type="plane" size="2 2 0.1" rgba="0.4 0.5 0.6 1"/>
<body pos="0.4 0 1"><freejoint/><geom type="capsule" size="0.05 0.2" rgba="1 0.5 0 1"/></body>
</worldbody></mujoco>
