package volvis.render;

import java.util.Locale;

/**
 * The ray functions. Each constant names the class that traces one ray in that mode; adding a mode
 * means one class and one line here.
 */
public enum RenderMode {
    SLICER("slicer", false, SlicerFunction::new),
    MIP("mip", false, MipFunction::new),
    COMPOSITE("composite", false, CompositeFunction::new),
    TF2D("tf2d", true, TransferFunction2DFunction::new);

    private final String label;
    private final boolean needsGradient;
    private final RayFunction.Factory factory;

    RenderMode(String label, boolean needsGradient, RayFunction.Factory factory) {
        this.label = label;
        this.needsGradient = needsGradient;
        this.factory = factory;
    }

    /** The name used on the command line. */
    public String label() {
        return label;
    }

    /** True if the mode needs the gradient whatever the shading setting. */
    public boolean needsGradient() {
        return needsGradient;
    }

    RayFunction create(Frame frame) {
        return factory.create(frame);
    }

    public static RenderMode fromLabel(String s) {
        for (RenderMode m : values()) {
            if (m.label.equals(s.toLowerCase(Locale.ROOT))) {
                return m;
            }
        }
        throw new IllegalArgumentException("unknown mode '" + s + "' (slicer, mip, composite, tf2d)");
    }
}
