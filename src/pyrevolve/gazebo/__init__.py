"""Revolve's Gazebo-era client package, kept so manager scripts import as before."""
