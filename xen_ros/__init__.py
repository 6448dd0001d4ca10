"""xen_ros: thin rclpy nodes that convert messages and call xen_core."""
