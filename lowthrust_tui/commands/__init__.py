"""Subcommands of the lowthrust CLI."""
