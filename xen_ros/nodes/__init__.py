"""The rclpy nodes of the xen graph: the generic expert node, the fusion, the tracker, the overlay and their base."""
