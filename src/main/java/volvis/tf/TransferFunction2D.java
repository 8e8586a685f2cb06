package volvis.tf;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import volvis.volume.GradientVolume;
import volvis.volume.JointHistogram;

/**
 * A gradient-based 2D transfer function: a list of {@link TriangleWidget}s combined as Levoy does,
 * α = 1 − Π (1 − α_n), with colour the opacity-weighted mean Σ α_n c_n / Σ α_n of the widgets' colours.
 */
public final class TransferFunction2D {
    @FunctionalInterface
    public interface Listener {
        void changed(TransferFunction2D tf);
    }

    private final List<TriangleWidget> widgets = new ArrayList<>();
    private final List<Listener> listeners = new CopyOnWriteArrayList<>();

    private final EditHistory<List<TriangleWidget>> history;

    public TransferFunction2D(List<TriangleWidget> widgets) {
        this.widgets.addAll(widgets);
        history = new EditHistory<>(List.copyOf(widgets), ws -> {
            this.widgets.clear();
            this.widgets.addAll(ws);
            changed();
        });
    }

    /** This function's undo history; its states are the lists of widgets. */
    public EditHistory<?> history() {
        return history;
    }

    /** True if the widgets changed since the function was created or last marked saved (loaded or saved). */
    public boolean hasUnsavedEdits() {
        return history.isModified();
    }

    /** The data-driven default of {@link DefaultTransferFunctions#twoD}: a widget on the sharpest boundary. */
    public static TransferFunction2D defaultFor(GradientVolume g) {
        double[] s = g.volume().spacing();
        return DefaultTransferFunctions.twoD(g, JointHistogram.of(g, 256, 128), g.volume().histogram(),
                Math.min(s[0], Math.min(s[1], s[2])));
    }

    public List<TriangleWidget> widgets() {
        return Collections.unmodifiableList(widgets);
    }

    public int size() {
        return widgets.size();
    }

    public TriangleWidget widget(int i) {
        return widgets.get(i);
    }

    public int add(TriangleWidget w) {
        widgets.add(w);
        changed();
        return widgets.size() - 1;
    }

    public void set(int i, TriangleWidget w) {
        if (w.equals(widgets.get(i))) {
            // the widget as it is (a field put back, a value entered again): no edit
            return;
        }
        widgets.set(i, w);
        changed();
    }

    public void remove(int i) {
        widgets.remove(i);
        changed();
    }

    public void setWidgets(List<TriangleWidget> ws) {
        List<TriangleWidget> copy = List.copyOf(ws); // ws may be this function's own widgets()
        widgets.clear();
        widgets.addAll(copy);
        changed();
    }

    /**
     * Replaces the widgets as if the function had been created with them: nothing to undo, nothing
     * unsaved (a default that arrives after the function was shown, not an edit). Listeners are told.
     */
    public void resetTo(List<TriangleWidget> ws) {
        List<TriangleWidget> copy = List.copyOf(ws); // ws may be this function's own widgets()
        widgets.clear();
        widgets.addAll(copy);
        history.reset(List.copyOf(widgets));
        for (Listener l : listeners) {
            l.changed(this);
        }
    }

    public void addListener(Listener l) {
        listeners.add(l);
    }

    public void removeListener(Listener l) {
        listeners.remove(l);
    }

    private void changed() {
        history.changed(List.copyOf(widgets));
        for (Listener l : listeners) {
            l.changed(this);
        }
    }

    /** The widgets packed into primitive arrays for the renderer's inner loop. */
    public Packed pack() {
        int n = widgets.size();
        Packed p = new Packed(n);
        for (int i = 0; i < n; i++) {
            TriangleWidget w = widgets.get(i);
            p.base[i] = (float) w.baseIntensity();
            p.radius[i] = (float) w.radius();
            p.alpha[i] = (float) w.opacity();
            p.r[i] = (float) w.r();
            p.g[i] = (float) w.g();
            p.b[i] = (float) w.b();
        }
        return p;
    }

    /** Immutable arrays of the widgets' parameters, one entry per widget. */
    public static final class Packed {
        public final float[] base;
        public final float[] radius;
        public final float[] alpha;
        public final float[] r;
        public final float[] g;
        public final float[] b;

        Packed(int n) {
            base = new float[n];
            radius = new float[n];
            alpha = new float[n];
            r = new float[n];
            g = new float[n];
            b = new float[n];
        }

        public int size() {
            return base.length;
        }

        /**
         * False only if no widget can give a sample of value {@code f} any opacity while its gradient
         * magnitude is at most {@code gradBound}: for every widget of non-zero opacity, |f_v − f| exceeds
         * r · gradBound, computed as {@link #classify} computes |f_v − f| and r |∇f|, so that by the
         * monotonicity of float multiplication {@link #classify} then returns 0 for every |∇f| up to the
         * bound. Lets the renderer pass over a sample before interpolating its gradient.
         */
        public boolean mayReach(float f, float gradBound) {
            for (int i = 0; i < base.length; i++) {
                if (alpha[i] > 0 && Math.abs(base[i] - f) <= radius[i] * gradBound) {
                    return true;
                }
            }
            return false;
        }

        /**
         * Levoy's classification (1988, eq. 3) of a sample with value f and gradient magnitude |∇f|: widget
         * n gives α_n = α_v where |∇f| = 0 and f = f_v; α_v (1 − |f_v − f| / (r |∇f|)) where |∇f| > 0 and
         * |f_v − f| ≤ r |∇f|; 0 elsewhere. They combine as α = 1 − Π (1 − α_n), with colour
         * Σ α_n c_n / Σ α_n. Writes the colour (not premultiplied) and α into {@code dest} = {r, g, b, a};
         * returns α. The renderer's only path to the widgets' opacity.
         */
        public float classify(float f, float gradMagnitude, float[] dest) {
            float transparency = 1f;
            float sr = 0;
            float sg = 0;
            float sb = 0;
            float sa = 0;
            for (int i = 0; i < base.length; i++) {
                float d = Math.abs(base[i] - f);
                float a;
                if (gradMagnitude > 0) {
                    float band = radius[i] * gradMagnitude;
                    a = d <= band ? alpha[i] * (1 - d / band) : 0f;
                } else {
                    a = d == 0 ? alpha[i] : 0f;
                }
                if (a > 0) {
                    transparency *= 1 - a;
                    sr += a * r[i];
                    sg += a * g[i];
                    sb += a * b[i];
                    sa += a;
                }
            }
            float alphaOut = 1 - transparency;
            if (sa > 0) {
                dest[0] = sr / sa;
                dest[1] = sg / sa;
                dest[2] = sb / sa;
            } else {
                dest[0] = 0;
                dest[1] = 0;
                dest[2] = 0;
            }
            dest[3] = alphaOut;
            return alphaOut;
        }
    }
}
