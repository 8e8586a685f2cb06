package volvis.gui;

import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import volvis.render.RenderSettings;
import volvis.tf.TransferFunction;
import volvis.tf.TransferFunction2D;

/**
 * What a view shows: the dataset with its transfer functions, and the render settings. Lives on
 * the Swing event thread; listeners hear what changed. Each pane of the window has one;
 * {@link SelectedState} stands for whichever pane is selected, for the panels that edit it. {@link #isAdjusting()} is true while the user
 * drags a slider, a control point or the view, so that frames are rendered at interactive quality.
 */
class ViewerState {
    enum Change { DATASET, GRADIENT, TRANSFER_FUNCTION, TRANSFER_FUNCTION_2D, SETTINGS, ADJUSTING }

    @FunctionalInterface
    interface Listener {
        void stateChanged(Change change);
    }

    private final List<Listener> listeners = new CopyOnWriteArrayList<>();
    private final TransferFunction.Listener tfListener = tf -> fire(Change.TRANSFER_FUNCTION);
    private final TransferFunction2D.Listener tf2Listener = tf -> fire(Change.TRANSFER_FUNCTION_2D);
    private Dataset dataset;
    // the window starts with shading and jitter on: the look users expect, without wood-grain rings
    private RenderSettings settings = RenderSettings.builder().shading(true).jitter(1).build();
    private int adjusting;

    Dataset dataset() {
        return dataset;
    }

    void setDataset(Dataset d) {
        if (dataset != null) {
            dataset.transferFunction().removeListener(tfListener);
            dataset.transferFunction2D().removeListener(tf2Listener);
        }
        dataset = d;
        d.transferFunction().addListener(tfListener);
        d.transferFunction2D().addListener(tf2Listener);
        fire(Change.DATASET);
    }

    /**
     * Stops listening to the dataset's transfer functions (which a linked pane may share), for a pane that is
     * gone: their edits no longer ask it for frames nor keep it alive.
     */
    void release() {
        if (dataset != null) {
            dataset.transferFunction().removeListener(tfListener);
            dataset.transferFunction2D().removeListener(tf2Listener);
        }
    }

    /** The dataset's gradient (and joint histogram) arrived, or could not be computed. */
    void gradientChanged() {
        fire(Change.GRADIENT);
    }

    RenderSettings settings() {
        return settings;
    }

    void setSettings(RenderSettings s) {
        if (!s.equals(settings)) {
            settings = s;
            fire(Change.SETTINGS);
        }
    }

    private double frameBudgetMillis = FrameBudget.DEFAULT_MILLIS;

    /** The time an interactive frame may take (its resolution follows), in milliseconds. */
    double frameBudgetMillis() {
        return frameBudgetMillis;
    }

    void setFrameBudgetMillis(double ms) {
        if (!(ms > 0) || Double.isInfinite(ms)) {
            throw new IllegalArgumentException("the frame budget must be positive: " + ms);
        }
        if (ms != frameBudgetMillis) {
            frameBudgetMillis = ms;
            fire(Change.SETTINGS);
        }
    }

    boolean isAdjusting() {
        return adjusting > 0;
    }

    /** Marks the start (true) or end (false) of a drag; nested drags are counted. */
    void setAdjusting(boolean on) {
        boolean before = isAdjusting();
        adjusting = Math.max(0, adjusting + (on ? 1 : -1));
        if (before != isAdjusting()) {
            fire(Change.ADJUSTING);
        }
    }

    void addListener(Listener l) {
        listeners.add(l);
    }

    void removeListener(Listener l) {
        listeners.remove(l);
    }

    void fire(Change c) {
        for (Listener l : listeners) {
            l.stateChanged(c);
        }
    }
}
