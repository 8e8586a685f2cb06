package volvis.tf;

/** A node of a 1D transfer function: at {@code value}, this colour and opacity. */
public record ControlPoint(double value, TFColor color) {
    public ControlPoint {
        if (!Double.isFinite(value)) {
            throw new IllegalArgumentException("control point value must be finite: " + value);
        }
    }
}
