package volvis.render;

/**
 * The slicer's plane: across a grid axis (x sagittal, y coronal, z axial for a volume stored in
 * RAS or LPS order) or facing the viewer, at {@code position} from 0 to 1 of the way through the
 * volume along its normal (0.5: through the centre).
 */
public record Slice(Axis axis, double position) {
    public enum Axis {
        VIEW("view-aligned"), X("sagittal (x)"), Y("coronal (y)"), Z("axial (z)");

        private final String label;

        Axis(String label) {
            this.label = label;
        }

        /** The name in the window. */
        public String label() {
            return label;
        }

        /** The grid axis, 0 to 2, or −1 for the view-aligned plane. */
        public int index() {
            return ordinal() - 1;
        }

        /**
         * The world direction of this grid axis of {@code v} (its direction's column): the normal the plane is faced
         * from, on its + side; null for the view-aligned plane.
         */
        public double[] worldDirection(volvis.volume.Volume v) {
            int c = index();
            if (c < 0) {
                return null;
            }
            double[] d = v.direction();
            return new double[] {d[c], d[3 + c], d[6 + c]};
        }
    }

    public static final Slice CENTRE = new Slice(Axis.VIEW, 0.5);

    public Slice {
        if (axis == null) {
            throw new IllegalArgumentException("a slice needs an axis");
        }
        if (!(position >= 0 && position <= 1)) {
            throw new IllegalArgumentException("slice position must lie in [0, 1]: " + position);
        }
    }

    /** The voxel index (fractional) of the plane along a grid axis of {@code n} voxels. */
    public double voxel(int n) {
        return position * (n - 1);
    }
}
