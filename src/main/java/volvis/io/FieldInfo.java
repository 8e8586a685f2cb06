package volvis.io;

import java.util.Set;
import volvis.volume.DataType;

/**
 * A field a dataset offers: its name (for a component of a vector array {@code array:c}, or
 * {@code array:magnitude}) and the type its samples are stored as (float for a magnitude).
 *
 * @param array     the array in the file it comes from
 * @param component the component it takes, {@link #MAGNITUDE} for the vector's length, 0 for a scalar
 * @param components how many components the array has
 */
public record FieldInfo(String name, DataType type, String array, int component, int components) {
    public static final int MAGNITUDE = -1;
    private static final Set<String> BOOKKEEPING = Set.of("vtkGhostType", "vtkValidPointMask");

    public static FieldInfo scalar(String name, DataType type) {
        return new FieldInfo(name, type, name, 0, 1);
    }

    /** The fields a file array offers: itself if scalar, else each component and the magnitude. */
    public static java.util.List<FieldInfo> offered(String array, DataType type, int components) {
        if (components == 1) {
            return java.util.List.of(scalar(array, type));
        }
        java.util.List<FieldInfo> out = new java.util.ArrayList<>();
        for (int c = 0; c < components; c++) {
            out.add(new FieldInfo(array + ":" + c, type, array, c, components));
        }
        out.add(new FieldInfo(array + ":magnitude", DataType.FLOAT, array, MAGNITUDE, components));
        return out;
    }

    /** VTK's masks (ghost cells, valid points): kept, but not the field a user wants first. */
    public boolean bookkeeping() {
        return BOOKKEEPING.contains(array);
    }
}
