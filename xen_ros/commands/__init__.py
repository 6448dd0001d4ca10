"""ROS-side xen commands (run, bag, demo, ...): one module per command."""
