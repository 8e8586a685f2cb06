package volvis.gui;

import volvis.render.RenderSettings;

/**
 * The state of the selected pane, for the panels that edit it: every call goes to that pane's
 * {@link ViewerState}, and its changes are heard here. Selecting another pane tells the listeners
 * that the dataset and the settings changed, so the panels show the new pane's.
 */
final class SelectedState extends ViewerState {
    private ViewerState target;
    private final Listener forward = this::fire;

    SelectedState(ViewerState first) {
        select(first);
    }

    ViewerState target() {
        return target;
    }

    void select(ViewerState t) {
        if (t == target) {
            return;
        }
        if (target != null) {
            target.removeListener(forward);
        }
        target = t;
        t.addListener(forward);
        if (t.dataset() != null) {
            fire(Change.DATASET);
        }
        fire(Change.SETTINGS);
    }

    @Override
    Dataset dataset() {
        return target.dataset();
    }

    @Override
    void setDataset(Dataset d) {
        target.setDataset(d);
    }

    @Override
    RenderSettings settings() {
        return target.settings();
    }

    @Override
    void setSettings(RenderSettings s) {
        target.setSettings(s);
    }

    @Override
    boolean isAdjusting() {
        return target.isAdjusting();
    }

    @Override
    void setAdjusting(boolean on) {
        target.setAdjusting(on);
    }

    @Override
    double frameBudgetMillis() {
        return target.frameBudgetMillis();
    }

    @Override
    void setFrameBudgetMillis(double ms) {
        target.setFrameBudgetMillis(ms);
    }
}
