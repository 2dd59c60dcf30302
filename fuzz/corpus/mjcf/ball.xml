<mujoco><worldbody><body><joint type="ball"/></body></worldbody></mujoco>
