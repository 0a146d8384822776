# lab/, the studies (not the product): one smoke test that generates the studies' scenario families
# and loads every study's tuning spec (lab/test_lab.py). Nothing of the product reads lab/.
if(CATKIN_ENABLE_TESTING)
  add_rostest(lab/lab.test)
endif()
