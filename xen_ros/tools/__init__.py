"""The tools behind the ROS-side commands: bags, starting the graph, lockstep replay, profiles and the bench."""
