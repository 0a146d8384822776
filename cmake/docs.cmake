# The documentation's test: test/docs/test_docs.py checks that README.md and docs/*.md name only
# what exists (relative links and their headings, repository paths, `rosrun omni_gait X` programs).
# A plain Python unittest (no ROS graph) written as JUnit XML by rosunit; catkin_add_nosetests would
# skip it silently where python3-nose is not installed (Debian 12 and the set-up scripts have no nose).
catkin_run_tests_target(pyunit docs pyunit-docs.xml
  COMMAND "/usr/bin/python3 ${PROJECT_SOURCE_DIR}/test/docs/test_docs.py --gtest_output=xml:${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/pyunit-docs.xml")
