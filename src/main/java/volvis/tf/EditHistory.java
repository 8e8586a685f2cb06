package volvis.tf;

import java.util.ArrayDeque;
import java.util.Deque;
import java.util.function.Consumer;

/**
 * The undo and redo history of one transfer function, kept as snapshots of its immutable state
 * {@code S} (equal snapshots are the same state). The owner reports every change with
 * {@link #changed}; changes between {@link #beginEdit} and {@link #endEdit} (one drag) make one step.
 * {@link #isModified} tells whether the state differs from the one last marked saved (at creation,
 * on loading or saving), so that a window can ask before it throws edits away.
 */
public final class EditHistory<S> {
    /** Steps kept; the oldest are dropped beyond it. */
    static final int LIMIT = 500;
    private static long clock;

    private final Deque<S> undo = new ArrayDeque<>();
    private final Deque<S> redo = new ArrayDeque<>();
    private final Consumer<S> restore;
    private S current;
    private S saved;
    private S groupStart;
    private int depth;
    private boolean restoring;
    private long lastEdit;

    /** A history starting at {@code initial}, restoring states through {@code restore}. */
    public EditHistory(S initial, Consumer<S> restore) {
        this.current = initial;
        this.saved = initial;
        this.restore = restore;
    }

    /** The owner's state after a change. */
    void changed(S now) {
        if (restoring || depth > 0) {
            current = now;
            return;
        }
        if (!now.equals(current)) {
            push(current);
            current = now;
        }
    }

    private void push(S before) {
        undo.push(before);
        if (undo.size() > LIMIT) {
            undo.removeLast();
        }
        redo.clear();
        lastEdit = ++clock;
    }

    /** Starts an edit made of many changes (a drag): it becomes one step when the last one ends. */
    public void beginEdit() {
        if (depth++ == 0) {
            groupStart = current;
        }
    }

    public void endEdit() {
        if (depth > 0 && --depth == 0 && !current.equals(groupStart)) {
            push(groupStart);
        }
    }

    public boolean canUndo() {
        return depth == 0 && !undo.isEmpty();
    }

    public boolean canRedo() {
        return depth == 0 && !redo.isEmpty();
    }

    /** Goes back one step; returns false if there was none (or an edit is under way). */
    public boolean undo() {
        if (!canUndo()) {
            return false;
        }
        S to = undo.pop();
        redo.push(current);
        apply(to);
        lastEdit = ++clock;
        return true;
    }

    /** Goes forward one undone step; returns false if there was none. */
    public boolean redo() {
        if (!canRedo()) {
            return false;
        }
        S to = redo.pop();
        undo.push(current);
        apply(to);
        lastEdit = ++clock;
        return true;
    }

    private void apply(S s) {
        restoring = true;
        try {
            restore.accept(s);
            current = s;
        } finally {
            restoring = false;
        }
    }

    /** Starts afresh at {@code state}: nothing to undo or redo, nothing unsaved. */
    void reset(S state) {
        undo.clear();
        redo.clear();
        depth = 0;
        current = state;
        saved = state;
    }

    /**
     * Puts {@code now} in place of the state now, without a step to undo and with the redo kept: a change that is not
     * an edit (a function saved under a name takes that name).
     */
    void amend(S now) {
        current = now;
    }

    /** The state now is the one loaded or saved: no unsaved edits. */
    public void markSaved() {
        saved = current;
    }

    /** True if the state differs from the one created, loaded or saved last. */
    public boolean isModified() {
        return !current.equals(saved);
    }

    /** When this history last took or replayed a step, on a clock shared by all histories (0: never). */
    public long lastEdit() {
        return lastEdit;
    }
}
