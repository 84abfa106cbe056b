/**
 * The control panel generated from `mcl/attributes` (thesis 5.1.1): a slider for a number with a
 * range, a checkbox for a bool, a drop-down of its values for an enum, a number field otherwise;
 * one section per group, the shape-key section collapsed.
 */
import type { AttributeInfo } from '../protocol';
import { AttributeValue, AttributeValues, enumValues, groupAttributes, hasRange, stepFor } from './attributeValues';

export const SHAPE_KEY_GROUP = 'Shape keys';

export type ValueListener = (name: string, value: AttributeValue) => void;

function formatNumber(value: number, attribute: AttributeInfo): string {
  if (attribute.type === 'int') return String(Math.round(value));
  return String(Number(value.toFixed(6)));
}

function element<K extends keyof HTMLElementTagNameMap>(tag: K, className?: string, text?: string): HTMLElementTagNameMap[K] {
  const node = document.createElement(tag);
  if (className !== undefined) node.className = className;
  if (text !== undefined) node.textContent = text;
  return node;
}

export class ControlPanel {
  private inputs = new Map<string, (value: AttributeValue) => void>();
  /** Which sections the user opened or closed, kept across rebuilds after edits. */
  private sectionOpen = new Map<string, boolean>();

  constructor(
    private readonly container: HTMLElement,
    private readonly onValue: ValueListener,
  ) {}

  build(attributes: AttributeInfo[], values: AttributeValues): void {
    this.container.replaceChildren();
    this.inputs.clear();
    if (attributes.length === 0) {
      this.container.append(element('p', 'hint', 'This program has no attributes.'));
      return;
    }
    for (const [group, members] of groupAttributes(attributes)) {
      const section = element('details');
      section.dataset.group = group;
      section.open = this.sectionOpen.get(group) ?? group !== SHAPE_KEY_GROUP;
      section.addEventListener('toggle', () => this.sectionOpen.set(group, section.open));
      section.append(element('summary', undefined, `${group} (${members.length})`));
      for (const attribute of members) section.append(this.buildControl(attribute, values[attribute.name]));
      this.container.append(section);
    }
  }

  /** Shows new values (after Randomize) without rebuilding. */
  showValues(values: AttributeValues): void {
    for (const [name, show] of this.inputs) {
      if (name in values) show(values[name]);
    }
  }

  private buildControl(attribute: AttributeInfo, value: AttributeValue): HTMLElement {
    const row = element('div', 'attribute');
    row.dataset.attribute = attribute.name;
    if (attribute.doc) row.title = attribute.doc;
    const head = element('label', 'head');
    const name = element('span', 'name', attribute.name);
    head.append(name);
    row.append(head);

    if (attribute.type === 'bool') {
      const checkbox = element('input');
      checkbox.type = 'checkbox';
      checkbox.name = attribute.name;
      checkbox.checked = value === true;
      checkbox.addEventListener('change', () => this.onValue(attribute.name, checkbox.checked));
      head.append(checkbox);
      this.inputs.set(attribute.name, (v) => (checkbox.checked = v === true));
      return row;
    }

    if (attribute.type === 'enum') {
      // The values by name, in declaration order; the chosen name goes to mcl/preview as it is.
      const select = element('select', 'value');
      select.name = attribute.name;
      select.setAttribute('aria-label', attribute.name);
      for (const choice of enumValues(attribute)) select.append(new Option(choice, choice));
      select.value = String(value);
      select.addEventListener('change', () => this.onValue(attribute.name, select.value));
      head.append(select);
      this.inputs.set(attribute.name, (v) => (select.value = String(v)));
      return row;
    }

    const numberField = element('input');
    numberField.type = 'number';
    numberField.name = attribute.name;
    numberField.className = 'value';
    numberField.step = String(stepFor(attribute));
    numberField.value = formatNumber(value as number, attribute);
    head.append(numberField);

    const readNumber = (text: string): number | undefined => {
      const parsed = Number(text);
      if (text.trim() === '' || !Number.isFinite(parsed)) return undefined;
      return attribute.type === 'int' ? Math.round(parsed) : parsed;
    };

    if (hasRange(attribute)) {
      const slider = element('input');
      slider.type = 'range';
      slider.min = String(attribute.min);
      slider.max = String(attribute.max);
      slider.step = String(stepFor(attribute));
      slider.value = String(value);
      slider.setAttribute('aria-label', attribute.name);
      numberField.min = slider.min;
      numberField.max = slider.max;
      slider.addEventListener('input', () => {
        const v = readNumber(slider.value);
        if (v === undefined) return;
        numberField.value = formatNumber(v, attribute);
        this.onValue(attribute.name, v);
      });
      numberField.addEventListener('change', () => {
        const v = readNumber(numberField.value);
        if (v === undefined) return;
        // Out-of-range input goes to the server unclamped, which reports it as an error.
        slider.value = String(v);
        this.onValue(attribute.name, v);
      });
      row.append(slider);
      this.inputs.set(attribute.name, (v) => {
        slider.value = String(v);
        numberField.value = formatNumber(v as number, attribute);
      });
    } else {
      numberField.addEventListener('change', () => {
        const v = readNumber(numberField.value);
        if (v !== undefined) this.onValue(attribute.name, v);
      });
      this.inputs.set(attribute.name, (v) => (numberField.value = formatNumber(v as number, attribute)));
    }
    return row;
  }
}
