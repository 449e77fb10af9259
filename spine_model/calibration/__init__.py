"""Calibration: cervical (Panjabi 2001, Nightingale 2007) and thoracolumbar fits, and their writers."""
