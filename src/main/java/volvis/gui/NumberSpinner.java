package volvis.gui;

import java.awt.Color;
import java.awt.Insets;
import java.awt.event.FocusAdapter;
import java.awt.event.FocusEvent;
import java.awt.event.KeyEvent;
import java.text.ParseException;
import java.util.Locale;
import javax.swing.AbstractAction;
import javax.swing.BorderFactory;
import javax.swing.JComponent;
import javax.swing.JFormattedTextField;
import javax.swing.JSpinner;
import javax.swing.KeyStroke;
import javax.swing.SpinnerNumberModel;
import javax.swing.UIManager;
import javax.swing.border.Border;
import javax.swing.text.DefaultFormatter;
import javax.swing.text.DefaultFormatterFactory;

/**
 * A spinner for one number of a transfer function, a few columns wide whatever the range (a
 * SpinnerNumberModel's bounds would otherwise size the field for ±1e12). It has no bounds of its own:
 * the panel checks each value and, if it is refused, {@link #showError} marks the field red with the
 * reason as its tooltip until a valid value or a new selection replaces it, or Escape or leaving the field puts
 * back the value in force ({@link #revert}).
 */
final class NumberSpinner extends JSpinner {
    private static final Color ERROR_BACKGROUND = new Color(0xff, 0xd8, 0xd8);
    private final JFormattedTextField text;
    private final Border normal;
    private String error;
    /** True while the field shows nothing ({@link #blank}): a change of the model's step must not refill it. */
    private boolean blank;

    NumberSpinner(String name, int columns, double step) {
        super(new SpinnerNumberModel(Double.valueOf(0), null, null, Double.valueOf(step)));
        setName(name);
        text = ((JSpinner.DefaultEditor) getEditor()).getTextField();
        text.setName(name + "-text");
        DefaultFormatter format = new DefaultFormatter() {
            @Override
            public Object stringToValue(String s) throws ParseException {
                try {
                    double d = Double.parseDouble(s.trim());
                    if (Double.isFinite(d)) {
                        return d;
                    }
                } catch (NumberFormatException e) {
                    // falls through to the error below
                }
                showError("Not a number: " + s.trim());
                throw new ParseException(s, 0);
            }

            @Override
            public String valueToString(Object v) {
                return v instanceof Number n ? format(n.doubleValue()) : "";
            }
        };
        format.setValueClass(Double.class);
        format.setCommitsOnValidEdit(false);
        format.setOverwriteMode(false);
        text.setFormatterFactory(new DefaultFormatterFactory(format));
        text.setColumns(columns);
        text.setHorizontalAlignment(JFormattedTextField.RIGHT);
        normal = getBorder();
        // Escape, or leaving the field, while it shows a value refused puts back the value in force, as a text field's
        // Escape puts back its text: the refused one stayed, red, beside a point that kept the other
        text.getInputMap(JComponent.WHEN_FOCUSED).put(KeyStroke.getKeyStroke(KeyEvent.VK_ESCAPE, 0), "volvis-revert");
        text.getActionMap().put("volvis-revert", new AbstractAction() {
            @Override
            public void actionPerformed(java.awt.event.ActionEvent e) {
                if (error != null) {
                    revert();
                } else if (!blank) {
                    // nothing refused: Escape drops the edit not yet committed, as a formatted field's own Escape does
                    text.setValue(text.getValue());
                }
            }
        });
        text.addFocusListener(new FocusAdapter() {
            @Override
            public void focusLost(FocusEvent e) {
                // after the field's own commit or revert of its text
                javax.swing.SwingUtilities.invokeLater(NumberSpinner.this::revert);
            }
        });
    }

    /** The last value shown or accepted (NaN while blank): what {@link #revert} puts back. */
    private double inForce = Double.NaN;

    /**
     * While a refused value is shown, shows the value in force again, without the mark; otherwise nothing. Its listeners
     * are not told: the value in force is the owner's already, and putting it back is no edit.
     */
    void revert() {
        if (error == null) {
            return;
        }
        quiet = true;
        try {
            if (Double.isNaN(inForce)) {
                blank();
            } else {
                show(inForce);
            }
        } finally {
            quiet = false;
        }
    }

    /** True while {@link #revert} puts back the value in force: no change is told. */
    private boolean quiet;

    @Override
    protected void fireStateChanged() {
        if (!quiet) {
            super.fireStateChanged();
        }
    }

    /** Up to six significant digits, without trailing zeros or a thousands separator. */
    static String format(double d) {
        if (d == 0) {
            return "0";
        }
        if (Math.abs(d) >= 1e7 || Math.abs(d) < 1e-4) {
            return new java.math.BigDecimal(String.format(Locale.ROOT, "%.5e", d)).stripTrailingZeros().toString()
                    .replace("E+", "e").replace("E", "e");
        }
        return new java.math.BigDecimal(String.format(Locale.ROOT, "%.6g", d)).stripTrailingZeros().toPlainString();
    }

    double number() {
        return ((Number) getValue()).doubleValue();
    }

    /** Shows {@code v} (a new selection's): any error shown goes. */
    void show(double v) {
        inForce = v;
        setValue(v);
        // set the field too: after blank() the model may already hold v, and then no event refills it
        text.setValue(getValue());
        blank = false;
        clearError();
    }

    /** Shows nothing (no point selected), and no error. */
    void blank() {
        inForce = Double.NaN;
        text.setText("");
        blank = true;
        clearError();
    }

    /** The arrows' step; a blank field stays blank (the model's change event would show its last value again). */
    void setStep(double step) {
        if (step > 0 && Double.isFinite(step)) {
            ((SpinnerNumberModel) getModel()).setStepSize(step);
            if (blank) {
                text.setText("");
            }
        }
    }

    /** Marks the value refused: a red frame, a pale red field and {@code message} as the tooltip. */
    void showError(String message) {
        error = message;
        Insets i = normal != null ? normal.getBorderInsets(this) : new Insets(1, 1, 1, 1);
        setBorder(BorderFactory.createMatteBorder(Math.max(1, i.top), Math.max(1, i.left), Math.max(1, i.bottom),
                Math.max(1, i.right), Color.RED));
        text.setBackground(ERROR_BACKGROUND);
        setToolTipText(message);
        text.setToolTipText(message);
    }

    /** The mark goes, the value shown not taken as the one in force (it is about to be replaced). */
    void clearMark() {
        double keep = inForce;
        clearError();
        inForce = keep;
    }

    /** The value shown is accepted (its owner took it): the mark goes, and it is the value in force. */
    void clearError() {
        if (!blank) {
            inForce = number();
        }
        if (error == null) {
            return;
        }
        error = null;
        setBorder(normal);
        text.setBackground(UIManager.getColor("FormattedTextField.background"));
        setToolTipText(null);
        text.setToolTipText(null);
    }

    /** The reason the value shown was refused, or null. */
    String error() {
        return error;
    }
}
