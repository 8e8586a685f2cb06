package volvis.tf;

import java.util.ArrayList;
import java.util.Collections;
import java.util.Comparator;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import volvis.volume.Histogram;
import volvis.volume.Volume;

/**
 * A 1D transfer function: control points value → colour and opacity, the opacity joined piecewise linearly and the
 * colours blended in the function's {@link ColourSpace} (RGB: linearly), constant beyond the first and last point. A lookup table of {@link #TABLE_SIZE} entries over the
 * points' range is derived from the points and rebuilt on the first lookup after a change; listeners
 * hear of every change. Not thread-safe for writers: change it on one thread (the GUI's), and hand
 * renderers the immutable {@link #table()}.
 */
public final class TransferFunction {
    public static final int TABLE_SIZE = 4096;

    /** Hears that a transfer function changed. */
    @FunctionalInterface
    public interface Listener {
        void changed(TransferFunction tf);
    }

    /**
     * An immutable lookup table: entry i holds the function at lo + i / scale. Colours are not
     * premultiplied.
     */
    public static final class Table {
        public final float lo;
        public final float scale;
        public final float[] r;
        public final float[] g;
        public final float[] b;
        public final float[] a;

        Table(float lo, float scale, float[] r, float[] g, float[] b, float[] a) {
            this.lo = lo;
            this.scale = scale;
            this.r = r;
            this.g = g;
            this.b = b;
            this.a = a;
        }

        /** The table index for {@code v}, clamped to the table. */
        public int index(float v) {
            int i = (int) ((v - lo) * scale + 0.5f);
            return i < 0 ? 0 : (i >= r.length ? r.length - 1 : i);
        }

        /**
         * The opacities corrected for a sample step of {@code step} opacity units: a' = 1 − (1 − a)^step, so that
         * opacity means "per unit distance" whatever the step. The caller gives the step in units of
         * {@link TransferFunction#unitDistance} (one world unit for most scans, a voxel for grids in metres or
         * kilometres); DESIGN.md's step / 1 is the case of a unit of one world unit.
         */
        public float[] opacityForStep(double step) {
            float[] out = new float[a.length];
            for (int i = 0; i < a.length; i++) {
                out[i] = (float) (1 - Math.pow(1 - a[i], step));
            }
            return out;
        }
    }

    /** A snapshot for the history: the points, the name and the colour space. */
    private record State(List<ControlPoint> points, String name, ColourSpace space) {
    }

    private final List<ControlPoint> points = new ArrayList<>();
    private final List<Listener> listeners = new CopyOnWriteArrayList<>();
    private volatile Table table;
    private String name;
    private ColourSpace space = ColourSpace.RGB;
    private final EditHistory<State> history;

    /** A function through {@code points} (at least one), sorted by value, with no name (edited by hand). */
    public TransferFunction(List<ControlPoint> points) {
        this(points, null);
    }

    /** A function through {@code points} named for the preset it comes from ({@code null}: none). */
    public TransferFunction(List<ControlPoint> points, String name) {
        this(points, name, ColourSpace.RGB);
    }

    /** A function through {@code points}, named {@code name}, whose colours blend in {@code space}. */
    public TransferFunction(List<ControlPoint> points, String name, ColourSpace space) {
        setPoints(points, name, space);
        history = new EditHistory<>(state(), s -> {
            this.points.clear();
            this.points.addAll(s.points());
            this.name = s.name();
            this.space = s.space();
            changed();
        });
    }

    private State state() {
        return new State(List.copyOf(points), name, space);
    }

    /** How the colours blend between the points (RGB unless a preset said otherwise). */
    public ColourSpace colourSpace() {
        return space;
    }

    /** Blends the colours in {@code s} from now on: an edit by hand, so the function loses its name. */
    public void setColourSpace(ColourSpace s) {
        if (s != space) {
            space = java.util.Objects.requireNonNull(s);
            name = null;
            changed();
        }
    }

    /** A function of the same points and colour space, without a name or history, for another pane or a render. */
    public TransferFunction unnamedCopy() {
        return new TransferFunction(points, null, space);
    }

    /**
     * The name of the preset these points come from ("Bone", a preset file's Name, "Default (from the
     * data)"), or null once they were edited by hand.
     */
    public String name() {
        return name;
    }

    /**
     * This function was saved as the preset {@code presetName}: it takes that name, as a load of the file would give it,
     * and has no unsaved edits. Not an edit: no step to undo, the redo kept, and no listener told (the points and
     * colours are the same; a view that shows the name asks for it).
     */
    public void savedAs(String presetName) {
        name = presetName;
        history.amend(state());
        history.markSaved();
    }

    /** This function's undo history; its states hold the points, the name and the colour space. */
    public EditHistory<?> history() {
        return history;
    }

    /** True if the points changed since the function was created or last marked saved (loaded or saved). */
    public boolean hasUnsavedEdits() {
        return history.isModified();
    }

    /**
     * The distance, in world units, over which a transfer function's opacities hold for {@code v}
     * (VTK's ScalarOpacityUnitDistance): one world unit for grids whose smallest spacing lies
     * between 0.1 and 10 units (scans in millimetres, most test data; VTK's default, so our frames
     * match the anchor's); otherwise one voxel, the smallest spacing (a simulation in metres or
     * kilometres), so that the same preset gives the same look whatever the units.
     */
    public static double unitDistance(Volume v) {
        double[] s = v.spacing();
        double min = Math.min(s[0], Math.min(s[1], s[2]));
        return min >= 0.1 && min <= 10 ? 1 : min;
    }

    /** {@link #defaultFor(Volume, double)} with the volume's {@link #unitDistance}. */
    public static TransferFunction defaultFor(Volume v) {
        return defaultFor(v, unitDistance(v));
    }

    /**
     * The data-driven default of {@link DefaultTransferFunctions#oneD} over the volume's histogram, its
     * opacities scaled for the volume's size in opacity units ({@code unit}: see the render Scene).
     */
    public static TransferFunction defaultFor(Volume v, double unit) {
        return DefaultTransferFunctions.forVolume(v, v.histogram(), unit);
    }

    /** A grey ramp from transparent black at {@code lo} to opaque white at {@code hi}. */
    public static TransferFunction greyRamp(double lo, double hi) {
        return new TransferFunction(List.of(new ControlPoint(lo, new TFColor(0, 0, 0, 0)),
                new ControlPoint(hi, new TFColor(1, 1, 1, 1))));
    }

    public List<ControlPoint> points() {
        return Collections.unmodifiableList(points);
    }

    public int size() {
        return points.size();
    }

    public ControlPoint point(int i) {
        return points.get(i);
    }

    /** Replaces all points: an edit by hand, so the function loses its name. */
    public void setPoints(List<ControlPoint> newPoints) {
        setPoints(newPoints, null);
    }

    /** Replaces all points with those of the preset called {@code presetName}; the colour space stays. */
    public void setPoints(List<ControlPoint> newPoints, String presetName) {
        setPoints(newPoints, presetName, space);
    }

    /** Replaces all points and the colour space with those of the preset called {@code presetName}. */
    public void setPoints(List<ControlPoint> newPoints, String presetName, ColourSpace colourSpace) {
        if (newPoints.isEmpty()) {
            throw new IllegalArgumentException("a transfer function needs at least one control point");
        }
        // copied first: newPoints may be this function's own points()
        List<ControlPoint> copy = List.copyOf(newPoints);
        points.clear();
        points.addAll(copy);
        points.sort(Comparator.comparingDouble(ControlPoint::value));
        name = presetName;
        space = java.util.Objects.requireNonNull(colourSpace);
        changed();
    }

    /**
     * Adds a point and returns its index. In a Diverging function, a point inside a segment that passes through white
     * brings the segment's white middle with it (as {@code PresetIO} keeps it on reading): the blend between the points
     * is not the same curve once split, and with white kept the other half stays as it was and the centre stays put.
     */
    public int add(ControlPoint p) {
        if (space == ColourSpace.DIVERGING) {
            keepWhiteMiddle(p.value());
        }
        int i = 0;
        while (i < points.size() && points.get(i).value() <= p.value()) {
            i++;
        }
        points.add(i, p);
        name = null;
        changed();
        return i;
    }

    private void keepWhiteMiddle(double v) {
        for (int i = 1; i < points.size(); i++) {
            ControlPoint a = points.get(i - 1);
            ControlPoint b = points.get(i);
            if (v > a.value() && v < b.value()) {
                double mid = (a.value() + b.value()) / 2;
                if (v != mid && ColourSpace.divergesThroughWhite(a.color(), b.color())) {
                    points.add(i, new ControlPoint(mid, evaluate(mid)));
                }
                return;
            }
        }
    }

    /** Replaces point {@code i}; its value is clamped between its neighbours so the order holds. */
    public void set(int i, ControlPoint p) {
        double v = p.value();
        if (i > 0) {
            v = Math.max(v, points.get(i - 1).value());
        }
        if (i < points.size() - 1) {
            v = Math.min(v, points.get(i + 1).value());
        }
        ControlPoint q = new ControlPoint(v, p.color());
        if (q.equals(points.get(i))) {
            // the point as it is (a field put back, a value entered again): no edit, and the preset keeps its name
            return;
        }
        points.set(i, q);
        name = null;
        changed();
    }

    /** Removes point {@code i}, unless it is the last one left. */
    public void remove(int i) {
        if (points.size() > 1) {
            points.remove(i);
            name = null;
            changed();
        }
    }

    public void addListener(Listener l) {
        listeners.add(l);
    }

    public void removeListener(Listener l) {
        listeners.remove(l);
    }

    private void changed() {
        table = null;
        if (history != null) {
            history.changed(state());
        }
        for (Listener l : listeners) {
            l.changed(this);
        }
    }

    /**
     * The colour and opacity at {@code value}: between two points, the colour blended in the {@link #colourSpace} and the
     * opacity linearly.
     */
    public TFColor evaluate(double value) {
        ControlPoint first = points.get(0);
        if (value <= first.value()) {
            return first.color();
        }
        for (int i = 1; i < points.size(); i++) {
            ControlPoint b = points.get(i);
            if (value <= b.value()) {
                ControlPoint a = points.get(i - 1);
                double span = b.value() - a.value();
                return span > 0 ? space.blend(a.color(), b.color(), (value - a.value()) / span) : b.color();
            }
        }
        return points.get(points.size() - 1).color();
    }

    /** The lookup table, rebuilt from the points if they changed since the last call. */
    public Table table() {
        Table t = table;
        if (t == null) {
            t = buildTable();
            table = t;
        }
        return t;
    }

    private Table buildTable() {
        double lo = points.get(0).value();
        double hi = points.get(points.size() - 1).value();
        if (!(hi > lo)) {
            hi = lo + 1;
        }
        int n = TABLE_SIZE;
        float[] r = new float[n];
        float[] g = new float[n];
        float[] b = new float[n];
        float[] a = new float[n];
        double step = (hi - lo) / (n - 1);
        for (int i = 0; i < n; i++) {
            TFColor c = evaluate(lo + i * step);
            r[i] = (float) c.r();
            g[i] = (float) c.g();
            b[i] = (float) c.b();
            a[i] = (float) c.a();
        }
        return new Table((float) lo, (float) (1 / step), r, g, b, a);
    }
}
