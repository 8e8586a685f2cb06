package volvis.render;

import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.stream.Collectors;

/**
 * The registry of modes: one line per mode, naming the {@link ModeDefinition} its class declares. The
 * order is the window's: the mode's place (from 1) is its key in the view and, with Ctrl, anywhere in
 * the window, so a new mode goes at the end and the others keep their keys. Adding a mode is one class
 * (its ray function and its definition) and one line here.
 */
public enum RenderMode {
    SLICER(SlicerFunction.DEFINITION),
    MIP(MipFunction.DEFINITION),
    COMPOSITE(CompositeFunction.DEFINITION),
    TF2D(TransferFunction2DFunction.DEFINITION),
    MINIP(MinipFunction.DEFINITION),
    AVERAGE(AverageFunction.DEFINITION),
    ISO(IsosurfaceFunction.DEFINITION),
    // each line ends in a comma, so that the next mode's line is all a diff adds
    ;

    private final ModeDefinition definition;

    RenderMode(ModeDefinition definition) {
        this.definition = definition;
    }

    /** Everything the mode's class says about it. */
    public ModeDefinition definition() {
        return definition;
    }

    /** The name used on the command line. */
    public String label() {
        return definition.name();
    }

    /** The name the window shows. */
    public String displayName() {
        return definition.displayName();
    }

    /** The mode's key: its place in the registry, from 1. */
    public int key() {
        return ordinal() + 1;
    }

    /** True if Phong shading applies to this mode. */
    public boolean shades() {
        return definition.lighting() == ModeDefinition.Lighting.OPTIONAL;
    }

    /** True if the mode is lit whatever the shading setting (the isosurfaces). */
    public boolean alwaysLit() {
        return definition.lighting() == ModeDefinition.Lighting.ALWAYS;
    }

    /** True if the pixel's colour comes from the settings' colour map. */
    public boolean usesColourMap() {
        return definition.colouring() == ModeDefinition.Colouring.COLOUR_MAP;
    }

    /** True if the mode needs the gradient volume whatever the shading setting. */
    public boolean needsGradient() {
        return definition.needsGradient(false);
    }

    RayFunction create(Frame frame) {
        return definition.factory().create(frame);
    }

    /** The command line's names of all modes, in order. */
    public static List<String> labels() {
        return Arrays.stream(values()).map(RenderMode::label).toList();
    }

    /** "slicer, mip, composite or tf2d": the names for help texts and messages. */
    public static String labelList() {
        List<String> l = labels();
        return l.size() == 1 ? l.get(0) : String.join(", ", l.subList(0, l.size() - 1)) + " or " + l.get(l.size() - 1);
    }

    /** The mode of command-line name {@code s}, in any case; refuses an unknown name, listing the known ones. */
    public static RenderMode fromLabel(String s) {
        String want = s.trim().toLowerCase(Locale.ROOT);
        for (RenderMode m : values()) {
            if (m.label().equals(want)) {
                return m;
            }
        }
        throw new IllegalArgumentException("unknown mode '" + s + "' (" + String.join(", ", labels()) + ")");
    }

    /** The names of all modes, for picocli's {@code ${COMPLETION-CANDIDATES}} in help texts. */
    public static final class Labels implements Iterable<String> {
        @Override
        public java.util.Iterator<String> iterator() {
            return labels().iterator();
        }
    }

    static {
        // two classes declaring one name would make the command line ambiguous
        if (Arrays.stream(values()).map(RenderMode::label).collect(Collectors.toSet()).size() != values().length) {
            throw new IllegalStateException("two modes share a name: " + labels());
        }
    }
}
