package org.neatbiped;

/**
 * The inputs of a controller genome (NeatBiped.controllerInputsLayout): whether it has the clock
 * (the sine and cosine of its phase, inputs 11 and 12) and the vestibular sense (the waist's roll,
 * pitch and yaw, its last three inputs). {@code NeatBiped.controllerInputsFor(clock ? 1 : 0,
 * vestibular ? 1 : 0)} is its input count.
 */
public record ControllerInputsLayout(boolean clock, boolean vestibular) {
    /** The input count of this layout: 11, 13, 14 or 16. */
    public int numInputs() {
        return NeatBiped.controllerInputsFor(clock ? 1 : 0, vestibular ? 1 : 0);
    }
}
