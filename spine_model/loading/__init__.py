"""What loads the model: pulses, measured inputs (NBDL), signal filtering, posture and equilibria under gravity."""
