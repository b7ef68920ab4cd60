kind: user-artery   # placeholder for the workflow tests (mock stages)
mesh: user_example.stl
centerline: user_example_centerline.csv
