"""Drive shaft and gearboxes."""
