# tendon_sensor: the tendon arm's angle sensors as a channel (AI Memo 617 section 7.2, item 1b:
# velocities estimated from the angles by backward differences).
cosim_add_subdirs(model service tests)
