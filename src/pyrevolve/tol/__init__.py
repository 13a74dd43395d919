"""Revolve's "triangle of life" client package, kept so manager scripts import as before."""
