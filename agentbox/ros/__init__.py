"""Agents on ROS: SAVI ROS BDI's topics over ROS 1 (rospy) or ROS 2 (DDS), docs/ros.md."""

from agentbox.ros.bridge import Bridge, Topics, Transport, TransportError
from agentbox.ros.environment import BridgeEnvironment, WorldNode

__all__ = ["Bridge", "BridgeEnvironment", "Topics", "Transport", "TransportError", "WorldNode"]
